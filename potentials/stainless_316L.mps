# UNITS: si DATE: 2026-12-18 CONTRIBUTOR: lammps-mps developers
# Austenitic stainless steel AISI 316L (UNS S31603), annealed. Sources:
# [1] ASM Handbook Vol. 1 / AK Steel 316L data (MatWeb, 316L annealed): rho 8000 kg/m3,
#     E 193 GPa, nu 0.30, c_p 500 J/(kg K) (0-100 C), thermal conductivity 16.3 W/(m K) at
#     100 C, melting range about 1375-1400 C (1648-1673 K), annealed yield ~290 MPa and UTS
#     ~558 MPa typical (ASTM A240 minimum UTS 485 MPa).
# [3] Mills, Recommended values of thermophysical properties for selected commercial alloys
#     (2002), 316 curve fits as coded in MOOSE (ThermalSS316Properties): at 298 K rho 7957,
#     c_p 483, k 13.8 W/(m K); k 15.4 at 373 K and about 24 at 1000 K. A cross-check of [1]:
#     the constant k of 16.3 sits between room temperature and the temperatures of an impact.
# [2] Johnson-Cook set A 305 MPa, B 1161 MPa, n 0.61, C 0.01, m 0.517, T_m 1673 K, rate0 1/s
#     (rate0 as used in the machining literature, not checked). Attributed to Chandrasekaran,
#     M'Saoubi & Chazal, Machining Sci. Technol. 9 (2005) 131, who fitted it to split-Hopkinson-
#     bar compression tests together with orthogonal-cutting data; it is one of the 316L sets
#     compared by Umbrello, M'Saoubi & Outeiro (Int. J. Mach. Tools Manuf. 47 (2007) 462) and
#     is quoted by Karkalos & Markopoulos (Procedia Manuf. 22 (2018) 107). Neither the primary
#     paper nor the secondary tables could be read in the stored public material (titles only),
#     so the set is as given in this project's reading guide.
#     Why this set: 316L has only weak JC sets, all from machining (inverse fits to cutting
#     forces and chip temperatures, e.g. Tounsi et al. 2002) or from quasi-static and hot
#     compression (forming). This one is the only one known here that uses Hopkinson-bar data,
#     i.e. rates of 1e3-1e4 1/s; it remains a machining-oriented fit, weak for impact. Note that
#     m 0.517 < 1 gives a steep thermal softening just above T_ref.
# [F] CRC Handbook of Chemistry and Physics, enthalpy of fusion of the elements (as recalled):
#     Fe 13.81 kJ/mol, pure iron's value used for the alloy.
# [V] 'Reliable data for high-temperature viscosity and surface tension: results from a European
#     project' (2001; its abstract read in the stored public pages): liquid Fe,
#     log10(eta / mPa s) = -0.6494 + 2568 / T, pure iron's, used for the alloy at its T_m.
material SS_316L
  density               8000     # [1] ([3]: 7957 at 298 K)
  youngs_modulus        193e9    # [1]
  poisson_ratio         0.30     # [1]
  specific_heat         500      # [1] ([3]: 483 at 298 K)
  thermal_conductivity  16.3     # [1] at 100 C ([3]: 13.8 at 298 K)
  melting_temperature   1673     # [1] liquidus; the T_m quoted with [2]
  latent_heat_fusion    247e3    # [F] 13.81 kJ/mol / 55.845 g/mol, pure Fe for the alloy
  melt_viscosity        0.00768  # [V] Pa s
  reference_temperature 298      # room temperature, as copper.mps
  tensile_strength      558e6    # [1] UTS, annealed, typical
  taylor_quinney        0.9      # common choice for metals (Taylor & Quinney 1934)
  johnson_cook          305e6 1161e6 0.61 0.01 0.517 1.0   # [2] A B n C m rate0
  hardening             johnson_cook   # the law used ('fix mps/plastic hardening curve': the curve)
  # The multilinear curve tabulated from [2] at the reference rate and temperature,
  # sigma = A + B eps_p^n at eps_p = 0, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, as total strain
  # eps_p + sigma/E: derived, not a measured curve.
  curve 0.00158031  305e6
  curve 0.0119428   374.957e6
  curve 0.0221335   411.773e6
  curve 0.0525478   491.726e6
  curve 0.103057    589.992e6
  curve 0.203834    739.971e6
  curve 0.505522    1065.68e6
  curve 1.0076      1466e6
  curve 2.01076     2076.99e6
end
