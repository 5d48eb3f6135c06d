# The 45-degree slew of the hub with two booms (data/configs/hub-slew45.yaml) over the structure:
# the booms' bending stiffness EI (both booms share the section) and the mass of the instrument
# at the tip of boom a (the other stays 5 kg: an unbalanced payload), nine cases.
#   scole-sim sweep data/sweeps/hub-boom-ei-tip-mass.yaml -j 2 -o out/hub-sweep
# Model keys are set as model.KEY, list elements by name (docs/config.md, "Model keys"); each
# case keeps its resolved model as case-NNNN/model.yaml and draws the base's pictures.
base: ../configs/hub-slew45.yaml
parameters:
  - key: model.sections.boom.EI
    values: [3.0e3, 6.09e3, 1.2e4]      # N m^2
  - key: model.lumped_masses[instrument_a].mass
    values: [2, 5, 10]                  # kg
report: [maneuver.final_time, residual.energy.hub_torque, residual.energy.distributed,
         loads.root_a.hub_torque.moment_y.max_abs, loads.root_a.distributed.moment_y.max_abs,
         pointing.instrument.hub_torque.peak_after_maneuver,
         "tip.by_scheme.hub_torque.min[0]"]
