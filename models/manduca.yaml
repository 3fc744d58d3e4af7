# Manduca sexta (5th instar): the animal's body and a wave gait generated from it, merged
# over the defaults (caterpillar.yaml). Built-in config `manduca` (package data; models/
# holds a generated copy): `caterpillar-mj crawl --config manduca` or
# `--config models/manduca.yaml`, load_config("manduca"), or the dm-control suite's config=.
# Sources: [B] biology (thesis 2.1, 8.1, Table 8.1), [S] thesis model value kept,
# [T] tuned here; docs/manduca.md names the measurement behind every [T].
geometry:
  n_segments: 11             # [B 2.1] 3 thoracic + 8 abdominal segments
  strut_length_m: 5.54e-3    # [B Table 8.1] stance segment length 5.54 mm (11 x 5.54 = 61 mm)
masses:
  segment_mass_kg: 0.18e-3   # [B 8.1] 0.18 g per segment: 1.98 g in all
cable:
  rest_length_relaxed_m: 7.5e-3   # [T] L0 at c = 0: the relaxing segment regains 5.54 mm stance
                                  #     within a 0.25 s step (6.85 mm, the thesis 5.5 x 5.54/4.45,
                                  #     left it at 5.38 mm)
  rest_length_shrunk_m: 2.4e-3    # [T] L0 at c = 1: stride 8.59 mm at 33 % length change
                                  #     (2.2 mm: 9.0 mm; 2.6 mm: 8.2 mm)
  damping_n_s_m: 0.5              # [S] the former thesis-model default (that one is now 0.35)
strut:
  damping_n_s_m: 0.1              # [T] H3 cable force change 19.5 % (docs/manduca.md; 0.5, the
                                  #     cables' C, gives > 21 %): the strut's damping resists the fast
                                  #     33 % shrink, and the shrinking cables carry it (stride 8.71 mm)
legs:
  # [B 2.1] legs only where the animal has them. Bar j is the posterior bar of segment
  # j+1, tail to head A8 (terminal), A7, A6, A5, A4, A3, A2, A1, T3, T2, T1: terminal
  # prolegs on bar 0, prolegs of A6-A3 on bars 2-5, true legs of T3-T1 on bars 8-10.
  layout: [0, 2, 3, 4, 5, 8, 9, 10]
  reach_m: 3.5e-3            # [T] upside down a hanging span stands 2-4 mm off the ceiling:
                             #     3 mm (thesis model) left a lowering leg 0.4 mm short; 4.5 mm
                             #     legs pushed the body off the concave foot of the wall
  search_speed_m_s: 0.03     # [T] upside down: period 4.4 s at 0.01 m/s, 3.5 s at 0.03
cpg:
  gait: wave                 # control.cpg: the stride generated from the body and its legs
  wave_segments: 5           # [B/T] 5 segments at ~33 %: 8.59 mm stride (4 reach 8.0 mm only
                             #     at 42 %, beyond the 40 % the thesis reports; docs/manduca.md)
  wave_segments_pull_off: 4  # [T] gravity pulling off (ceiling): a 5-segment tail end hangs
                             #     14 mm, beyond the legs' reach; 4 stay attached
  wave_overlap_steps: 1      # [T] the next stride starts when the last leg (T1) lands: stride
                             #     duration 2.77 s ~ period 2.78 s, as the animal (2.78 / 2.81)
  hold_command: 0.72         # [T] L0(0.72) = 3.73 mm; with shrink 1.0 for 0.3 s: 33 % change
  lower_delay_step1_s: 0.4   # [T] bar 0 lands after the 5 segments have shrunk (0.35 s: 8.2 mm)
  lower_delay_s: 0.2         # [T] steps of 0.25 s: a new stride every 2.78 s (Table 8.1: 2.81)
  stance_command: 0.3        # the former thesis-model defaults, which this model was tuned with
  lift_delay_s: 0.05
  lower_delay_last_s: 0.2
  wave_overlap_steps_axial: 2  # [T] on a wall the next stride starts one step earlier: 2.64 mm/s
                             #     (1, as on flat: 2.47; 3: 2.75; 4: 2.93); flat would crawl 3.34
                             #     mm/s at a 2.57 s period with 2, beyond the animal's 2.81 s
  arrival_fraction_axial: 0.8  # [T] on the wall A1, A2 took 0.37-0.43 s to regain 95 %: 2.18 mm/s;
                             #     0.9: 2.23, 0.85: 2.28, 0.8 (and 0.7, 0.6: the step then ends
                             #     when the bar is lowered): 2.32
  lower_advance_pull_off_s: 0.13  # [T] hanging legs are lowered 0.07 s into the step, not 0.2: they
                                 #     touched the ceiling 0.13-0.19 s after lowering (flat: 0.01-0.06);
                                 #     0: 0.31 mm/s (stalls), 0.05: 2.47, 0.1: 2.61, 0.13: 2.69, 0.15: 2.73
posture:                     # the posture reflex (control.posture): the response to gravity
  gravity_bend_command: 0.3  # [T] gravity bend gain: 0.2 loses the ceiling, 0.4 slows it
  span_sag_factor: 0.0       # [T] no span reflex on the ceiling once hanging legs are lowered early:
                             #     2.69 mm/s (0.25: 2.60, 0.5: 2.50, 1 (the reflex as on walls): 2.30)
  legless_stance_reset_axial: true  # [T] on the wall A1-A2 and A7 stayed at 3.9-4.1 mm
                             #     (stance 5.5 mm): the stance fit kept what the weight above
                             #     compressed; without the reset the wall climbs 2.01 mm/s, with it 2.64
  span_buckle_factor: 0.0    # [T] no span reflex on the wall: 2.64 mm/s (0.3: 2.56, 0.6: 2.50,
                             #     1, the reflex as on the ceiling: 2.44)
  search_unheld_s: 0.5       # [T] a leg lowered 0.5 s without touching holds nothing in the reflex:
                             #     1 of 16 randomized ceiling crawls lost its front (T3 never
                             #     reached the ceiling) without; every lowered leg of the nominal
                             #     runs touches within 0.2 s, so they are unchanged
