# Thesis §2.2.4: every expiratory (internal interosseous) intercostal at once, activation 0.5;
# the diameters should shrink.
pneuma_scenario: 1
name: all expiratory intercostals
materials:
  bone: {law: neo_hookean, mu: 569.23, lambda: 853.85}
  cartilage: {law: neo_hookean, mu: 65.38, lambda: 98.08}
  intercostal_muscle: {law: hill_muscle, c: 0.009348, b: 1.4939, T0: 0.3, force_length: intercostal}
# The thesis fixes the bottom of the vertebral column. The phantom's (and TotalSegmentator's)
# vertebrae are separate bodies, the discs between them unlabelled, so fixing the bottom alone
# would leave T1-T11 and the whole rib cage floating: every vertebra is held instead, which
# keeps the ribs' rotation about their costovertebral joints free.
supports:
  - {tissue: vertebra, components: [x, y, z]}
muscles:
  - name: expiratory
    groups: [internal_intercostal]
    gamma: 0.5
    alpha: [[0, 0], [1, 1]]
time: {end: 1, step: 0.25, max_step: 0.5}
outputs:
  times: [0.5, 1]
  probes: [point_a, rib_left_1_lateral, rib_right_1_lateral, rib_left_2_lateral, rib_right_2_lateral, rib_left_3_lateral, rib_right_3_lateral, rib_left_4_lateral, rib_right_4_lateral, rib_left_5_lateral, rib_right_5_lateral, rib_left_6_lateral, rib_right_6_lateral, rib_left_7_lateral, rib_right_7_lateral, rib_left_8_lateral, rib_right_8_lateral, rib_left_9_lateral, rib_right_9_lateral, rib_left_10_lateral, rib_right_10_lateral]
