# UNITS: si DATE: 2026-12-18 CONTRIBUTOR: lammps-mps developers
# Commercially pure titanium, grade 2, with a PROVISIONAL Johnson-Cook line. Sources:
# [1] MatWeb / ASM Handbook data for CP Ti grade 2 (as potentials/titanium.mps): rho 4510 kg/m3,
#     E 102-105 GPa, nu 0.34, yield 275-340 MPa, UTS 344-430 MPa (345 MPa minimum), elongation
#     20 %, c_p ~520-523 J/(kg K), T_m ~1941 K; thermal conductivity 16.4 W/(m K) at 20 C
#     (unalloyed high-purity Ti: 21.9 W/(m K) at 300 K, CRC Handbook).
# [2] potentials/titanium.mps, Ti_grade2: the bilinear curve of the paper's model (yield 275 MPa
#     on the elastic line, 345 MPa at total strain 0.20).
# [3] Seo, Min & Yang, Int. J. Impact Eng. 31 (2005) 735: Johnson-Cook set of Ti-6Al-4V from
#     split-Hopkinson-bar tests at up to about 1100 C: A 1098 MPa, B 1092 MPa, n 0.93,
#     C 0.014, m 1.1 (as in this project's reading guide; the paper itself not read here).
#
# THE GAP: no primary Johnson-Cook set for CP titanium (grade 1 or 2) is known from the classic
# sources (Johnson & Cook 1983/1985, Johnson & Holmquist 1989), and none could be found and
# checked in the stored public material: CP-Ti dynamic studies found there (Nemat-Nasser, Guo &
# Cheng, Acta Mater. 47 (1999) 3705; Li, Xu & Bassim, J. Mater. Process. Technol. 2004,
# Zerilli-Armstrong from Hopkinson bar; Ahn, Huh & Yoon, Int. J. Mech. Sci. 98 (2015) 80;
# Gangireddy, Int. J. Metall. Met. Phys. 3 (2), 016, doi 10.35840/2631-5076/9216, a modified JC
# from pulse-heated Kolsky-bar tests, which shows that no single JC thermal exponent m fits
# CP-Ti because of dynamic strain ageing) give other laws, or their constants could not be
# read. So this line is constructed here, not taken from a fit:
#   A, B, n: the straight line through the two points of [2] (n = 1): A = 275 MPa and
#     B = 70 MPa / (0.20 - 345e6/105e9) = 355.846 MPa, so that at the reference rate and
#     temperature it reproduces [2] exactly up to plastic strain 0.197. Beyond that the JC
#     line keeps hardening linearly (987 MPa at eps_p 2), where [2] stays flat at 345 MPa.
#   C, m: borrowed from Ti-6Al-4V [3]. CP-Ti is known to be more rate sensitive than
#     Ti-6Al-4V, so C = 0.014 probably under-states its rate hardening.
#   T_m 1941 K from [1]; rate0 1/s (the reference rate of [3] not checked).
# Use it to study rate and temperature effects against Ti_grade2, not as measured behaviour.
# [F] CRC Handbook of Chemistry and Physics, enthalpy of fusion of the elements (as recalled):
#     Ti 14.15 kJ/mol.
# [V] Paradis & Rhim (electrostatic levitation), Int. J. Thermophys. 23 (2002) 825 (abstract read
#     in the stored public pages): liquid Ti, eta = 4.42 - 6.67e-3 (T - 1943 K) mPa s; at T_m.
material Ti_grade2_jc
  density               4510     # [1]
  youngs_modulus        105e9    # [1]
  poisson_ratio         0.34     # [1]
  specific_heat         523      # [1]
  thermal_conductivity  16.4     # [1] grade 2 at 20 C
  melting_temperature   1941     # [1]
  latent_heat_fusion    296e3    # [F] 14.15 kJ/mol / 47.867 g/mol, pure Ti
  melt_viscosity        0.00442  # [V] Pa s
  reference_temperature 293      # room temperature (20 C), as titanium.mps
  tensile_strength      345e6    # [1] UTS, minimum (as titanium.mps)
  taylor_quinney        0.9      # common choice for metals (Taylor & Quinney 1934)
  johnson_cook          275e6 355.846e6 1.0 0.014 1.1 1.0   # A B n: [2]; C m: [3]; constructed
  hardening             johnson_cook   # the law used ('fix mps/plastic hardening curve': the curve)
  # The multilinear curve tabulated from the JC line above at the reference rate and
  # temperature, sigma = A + B eps_p^n at eps_p = 0, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, as
  # total strain eps_p + sigma/E: derived, not a measured curve (up to eps_p 0.2 it is [2]).
  curve 0.00261905  275e6
  curve 0.0126529   278.558e6
  curve 0.0226868   282.117e6
  curve 0.0527885   292.792e6
  curve 0.102958    310.585e6
  curve 0.203297    346.169e6
  curve 0.504314    452.923e6
  curve 1.00601     630.846e6
  curve 2.0094      986.692e6
end
