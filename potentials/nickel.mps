# UNITS: si DATE: 2026-12-18 CONTRIBUTOR: lammps-mps developers
# Commercially pure nickel, Nickel 200 (UNS N02200, 99.0 % Ni min), annealed. Sources:
# [1] Special Metals, Nickel 200 & 201 data sheet (and MatWeb, Nickel 200 annealed): rho 8890
#     kg/m3, E 204 GPa, nu 0.31, c_p 456 J/(kg K) and thermal conductivity 70.2 W/(m K) at
#     21 C (high-purity Ni: 90.9 W/(m K) at 300 K, CRC Handbook; the impurities of Nickel 200
#     lower it), melting range 1435-1446 C (1708-1719 K), annealed yield ~148 MPa and UTS
#     ~462 MPa (data-sheet range for annealed forms about 380-550 MPa).
# [2] Johnson & Cook (1983), Proc. 7th Int. Symp. Ballistics, The Hague, 541, Table 1, Nickel
#     200: A 163 MPa, B 648 MPa, n 0.33, C 0.006, m 1.44, T_m 1726 K, room temperature as
#     T_ref, rate0 1/s (the table also lists, as recalled, rho 8900 kg/m3, c_p 446 J/(kg K)).
#     Fitted to
#     torsion tests over a range of rates, static tension, Hopkinson-bar tension and
#     Hopkinson-bar tests at elevated temperature. The numbers agree with the set given to this
#     project and with the reading guide; the table itself could not be read in the stored
#     public material (only the paper's abstract, which lists Nickel 200 among its metals).
# [F] CRC Handbook of Chemistry and Physics, enthalpy of fusion of the elements (as recalled):
#     Ni 17.48 kJ/mol.
# [V] 'Reliable data for high-temperature viscosity and surface tension: results from a European
#     project' (2001; its abstract read in the stored public pages): liquid Ni,
#     log10(eta / mPa s) = -0.5038 + 2029 / T, at T_m.
material Ni_200
  density               8890     # [1]
  youngs_modulus        204e9    # [1]
  poisson_ratio         0.31     # [1]
  specific_heat         456      # [1] ([2]: 446)
  thermal_conductivity  70.2     # [1] Nickel 200 at 21 C
  melting_temperature   1726     # [2] (the T_m of the fit; [1]: 1708-1719 K for Nickel 200)
  latent_heat_fusion    298e3    # [F] 17.48 kJ/mol / 58.693 g/mol, pure Ni
  melt_viscosity        0.0047   # [V] Pa s
  reference_temperature 298      # [2] room temperature, 298 K as in copper.mps
  tensile_strength      462e6    # [1] UTS, annealed, typical
  taylor_quinney        0.9      # common choice for metals (Taylor & Quinney 1934)
  johnson_cook          163e6 648e6 0.33 0.006 1.44 1.0   # [2] A B n C m rate0
  hardening             johnson_cook   # the law used ('fix mps/plastic hardening curve': the curve)
  # The multilinear curve tabulated from [2] at the reference rate and temperature,
  # sigma = A + B eps_p^n at eps_p = 0, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, as total strain
  # eps_p + sigma/E: derived, not a measured curve.
  curve 0.00079902  163e6
  curve 0.011494    304.767e6
  curve 0.0216726   341.203e6
  curve 0.051981    404.121e6
  curve 0.102285    466.092e6
  curve 0.202667    543.991e6
  curve 0.503326    678.508e6
  curve 1.00398     811e6
  curve 2.00479     977.545e6
end
