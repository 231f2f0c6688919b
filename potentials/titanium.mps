# UNITS: si DATE: 2026-12-14 CONTRIBUTOR: lammps-mps developers
# Commercially pure titanium, grade 2. Sources: [1] MatWeb / ASM Handbook data for CP Ti grade 2:
# rho 4510 kg/m3, E 102-105 GPa, nu 0.34, yield 275-340 MPa, UTS 344-430 MPa, elongation 20%,
# c_p ~520-523 J/(kg K), T_m ~1941 K.
# No trustworthy Johnson-Cook set for CP-Ti was found, so none is given. The curve is bilinear
# from the handbook minima (yield 275 MPa on the elastic line, UTS 345 MPa at the 20% elongation,
# flat beyond): constructed, not a measured curve.
# [F] CRC Handbook of Chemistry and Physics, enthalpy of fusion of the elements (as recalled):
#     Ti 14.15 kJ/mol.
# [V] Paradis & Rhim (electrostatic levitation), Int. J. Thermophys. 23 (2002) 825 (abstract read
#     in the stored public pages): liquid Ti, eta = 4.42 - 6.67e-3 (T - 1943 K) mPa s; at T_m.
material Ti_grade2
  density               4510     # [1]
  youngs_modulus        105e9    # [1]
  poisson_ratio         0.34     # [1]
  specific_heat         523      # [1]
  melting_temperature   1941     # [1]
  latent_heat_fusion    296e3    # [F] 14.15 kJ/mol / 47.867 g/mol, pure Ti
  melt_viscosity        0.00442  # [V] Pa s
  reference_temperature 293      # room temperature (20 C)
  tensile_strength      345e6    # [1] UTS, minimum
  taylor_quinney        0.9
  curve 0.00261905 275e6         # yield on the elastic line, 275e6 / 105e9
  curve 0.20       345e6         # UTS at the elongation at break
end
