# UNITS: si DATE: 2026-12-14 CONTRIBUTOR: lammps-mps developers
# Steel substrate (the paper's "carbon" substrate read as a carbon steel). Sources:
# [1] generic steel: rho 7850 kg/m3, E 200 GPa, nu 0.30, c_p 477 J/(kg K), T_m 1793 K
#     (handbook values for carbon steels);
# [2] Johnson & Cook (1985), 4340 steel: A 792 MPa, B 510 MPa, n 0.26, C 0.014, m 1.03,
#     with T_ref 298 K and rate0 1/s.
# [F] CRC Handbook of Chemistry and Physics, enthalpy of fusion of the elements (as recalled):
#     Fe 13.81 kJ/mol, pure iron's value used for the alloy.
# [V] 'Reliable data for high-temperature viscosity and surface tension: results from a European
#     project' (2001; its abstract read in the stored public pages): liquid Fe,
#     log10(eta / mPa s) = -0.6494 + 2568 / T, pure iron's, used for the alloy at its T_m.
material steel_4340
  density               7850     # [1]
  youngs_modulus        200e9    # [1]
  poisson_ratio         0.30     # [1]
  specific_heat         477      # [1]
  melting_temperature   1793     # [1]
  latent_heat_fusion    247e3    # [F] 13.81 kJ/mol / 55.845 g/mol, pure Fe for the alloy
  melt_viscosity        0.00607  # [V] Pa s
  reference_temperature 298      # [2]
  tensile_strength      1.2e9    # ~UTS of quenched and tempered 4340 (handbook)
  taylor_quinney        0.9
  johnson_cook          792e6 510e6 0.26 0.014 1.03 1.0   # [2]
  hardening             johnson_cook   # the law used ('fix mps/plastic hardening curve': the curve)
  # curve tabulated from [2] at the reference rate and temperature (derived, not measured)
  curve 0.00396   792e6
  curve 0.0147301 946.018e6
  curve 0.0248822 976.433e6
  curve 0.0551302 1026.05e6
  curve 0.105361  1072.27e6
  curve 0.205638  1127.61e6
  curve 0.506089  1217.89e6
  curve 1.00651   1302.0e6
end
