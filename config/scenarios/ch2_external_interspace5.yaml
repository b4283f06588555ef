# Thesis §2.2.1: the external intercostal between ribs 5 and 6 contracts alone (both sides),
# activation 0.5 (alpha = 1, gamma = 0.5), the bottom of the vertebrae fixed. The model is the
# rib cage and its intercostal muscles (the thesis's chapter-2 model); the other interspaces'
# muscles are passive. Reported (thesis): cranial displacement of point a +0.2 mm, of the
# lateral extreme of rib 5 (b) -0.3 mm and of rib 6 (c) +1.0 mm.
pneuma_scenario: 1
name: external intercostal, interspace 5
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
  - name: external_5
    groups: [external_intercostal]
    interspaces: [5]
    gamma: 0.5
    alpha: [[0, 0], [1, 1]]
time: {end: 1, step: 0.25, max_step: 0.5}
outputs:
  times: [0.5, 1]
  probes: [point_a, rib_left_5_lateral, rib_left_6_lateral, rib_right_5_lateral, rib_right_6_lateral]
