# ch4_quiet_breathing_contact.yaml with the lungs sliding on the chest wall too (issue 8's
# option): the pleural layer's faces on the endothoracic fascia (`inner_thorax_surface`, its
# chest-wall side only: sliding_groups [endothoracic]) slide, held apposed (the pleural space
# stays closed); on the mediastinum and the diaphragm the layer stays joined. docs/breathing.md,
# "Diaphragm on the chest wall".
pneuma_scenario: 1
name: quiet breathing, porous lungs, the diaphragm and the lungs sliding on the chest wall
materials:
  bone: {law: neo_hookean, mu: 569.23, lambda: 853.85}
  cartilage: {law: neo_hookean, mu: 65.38, lambda: 98.08}
  tendon: {law: neo_hookean, mu: 5.18, lambda: 10.05}
  intercostal_muscle: {law: hill_muscle, c: 0.009348, b: 1.4939, T0: 0.3, force_length: intercostal}
  diaphragm_muscle: {law: hill_muscle, c: 0.009348, b: 1.4939, T0: 0.3, force_length: diaphragm}
  # The thesis gives no parameters for the pleural layer, only that it is incompressible, its
  # hydrostatic pressure the pleural pressure. That holds while its shear stiffness is small
  # against the pleural pressure swing (0.25 kPa): stretched along the chest wall, a stiffer
  # layer carries a deviatoric normal stress of order mu times the strain besides p (at 10 kPa
  # the reported pressure rose in inspiration). A fluid-like layer: the lung's shear modulus.
  pleura: {law: neo_hookean, mu: 6.92e-5, lambda: 0, incompressible: mixed}
  # Thesis §4.1.2: mu, lambda as printed; the permeability printed as 9.0e-5 "mm^2/(s MPa)" is
  # read as 9.0e-5 m^4/(N s) = 9.0e7 mm^4/(N s): at the printed value in mm the lung could not
  # breathe (docs/breathing.md gives the numbers).
  lung: {law: porous_neo_hookean, mu: 6.92e-5, lambda: 1.04e-4, permeability: 9.0e7}
  heart: {law: neo_hookean, mu: 0.21, lambda: 0.32}
  # The mediastinum and the endothoracic lining (the soft tissue between the pleural layer and
  # the ribs) close both pleural cavities: without them the pleural layers' outer faces are free
  # and the lungs follow the diaphragm at constant volume (docs/breathing.md). Not in the
  # thesis; a soft solid for fat and connective tissue: mu = 1 kPa, nu = 0.49 [estimate].
  mediastinum: {law: neo_hookean, mu: 1.0e-3, lambda: 0.049}
  endothoracic: {law: neo_hookean, mu: 1.0e-3, lambda: 0.049}
supports:
  - {tissue: vertebra, components: [x, y, z]}
muscles:
  - name: inspiratory_intercostals
    groups: [external_intercostal, parasternal_intercostal]
    gamma: 0.3
    alpha: {breathing: albanese, period: 5, inspiration: 1.875}
  - name: diaphragm
    groups: [diaphragm_costal, diaphragm_crural]
    gamma: 0.3
    alpha: {breathing: albanese, period: 5, inspiration: 1.875}
loads:
  - {type: pressure, name: abdominal_pressure, set: lower_diaphragm_surface, kpa: 2, curve: {breathing: albanese, period: 5, inspiration: 1.875}}
airways:
  - {set: airway_opening_left}
  - {set: airway_opening_right}
rest_state: {pleural_pressure_cmH2O: -5}
time: {end: 5, step: 0.125, max_step: 0.25}
outputs:
  times: [0.625, 1.25, 1.875, 2.5, 3.125, 3.75, 4.375, 5]
  probes: [point_a, left_dome_apex, right_dome_apex, rib_left_5_lateral, rib_right_5_lateral]
contacts:
  - {set: contact, penalty: 0.5, tied_band: 3, sliding: small}   # MPa/mm, mm
  - {set: inner_thorax_surface, penalty: 0.5, tied_band: 3, sliding: small, sliding_groups: [endothoracic]}
