# ch4_quiet_breathing.yaml with a lumped airway resistance of 1.5 cmH2O s / L between each
# lung's airway opening and the atmosphere (goes beyond the thesis, which names the missing
# airway resistance as the cause of its timing mismatch with 4D-CT): the same breath, with the
# air flow lagging the pleural pressure.
pneuma_scenario: 1
name: quiet breathing, porous lungs, airway resistance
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
  mediastinum: {law: neo_hookean, mu: 1.0e-3, lambda: 0.049}  # as ch4_quiet_breathing.yaml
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
  - {set: airway_opening_left, resistance: 1.5}    # cmH2O s / L (DuBois et al. 1956)
  - {set: airway_opening_right, resistance: 1.5}
rest_state: {pleural_pressure_cmH2O: -5}
time: {end: 5, step: 0.125, max_step: 0.25}
outputs:
  times: [0.625, 1.25, 1.875, 2.5, 3.125, 3.75, 4.375, 5]
  probes: [point_a, left_dome_apex, right_dome_apex, rib_left_5_lateral, rib_right_5_lateral]
