# UNITS: si DATE: 2026-12-18 CONTRIBUTOR: lammps-mps developers
# Test conductors for fix mps/heat (not real materials): diffusivity k / (rho c_p) = 1e-4 m2/s
# and a soft elastic modulus, so the static particles carry no waves that would limit the step.
material hot_conductor
  density               1000
  youngs_modulus        1
  poisson_ratio         0.3
  specific_heat         1000
  thermal_conductivity  100
  melting_temperature   1000
  reference_temperature 300
  curve                 1000 1000   # yield at strain 1000: elastic in these tests
end
material half_conductor
  density               1000
  youngs_modulus        1
  poisson_ratio         0.3
  specific_heat         500
  thermal_conductivity  25
  melting_temperature   1000
  reference_temperature 300
  curve                 1000 1000   # yield at strain 1000: elastic in these tests
end
material fusible_conductor
  density               1000
  youngs_modulus        1
  poisson_ratio         0.3
  specific_heat         1000
  thermal_conductivity  100       # diffusivity 1e-4 m2/s
  melting_temperature   500
  latent_heat_fusion    1e5       # Stefan number c_p (600 - 500) / L = 1
  reference_temperature 500       # solid at the melting temperature
  curve                 1000 1000 # elastic
end
