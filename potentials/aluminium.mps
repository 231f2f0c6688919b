# UNITS: si DATE: 2026-12-18 CONTRIBUTOR: lammps-mps developers
# Commercially pure aluminium, alloy 1100 (99.0 % Al min). Sources:
# [1] ASM Handbook Vol. 2 / Aluminum Association data for 1100-O: rho 2710 kg/m3, E 69 GPa,
#     nu 0.33, c_p 904 J/(kg K) at 20 C, thermal conductivity 222 W/(m K) at 25 C (high-purity
#     Al: 237 W/(m K) at 300 K, CRC Handbook), melting range 643-657 C (916-930 K), typical
#     yield 34 MPa and UTS 90 MPa in the O temper (H12 103/110, H14 117/124, H18 152/165 MPa).
# [2] The Johnson-Cook set used for "pure Al" in cold-spray impact models: A 148.4 MPa,
#     B 345.5 MPa, n 0.183, C 0.001, m 0.895, T_m 916 K, rate0 1/s. In the stored public
#     material it appears in a public OpenRadioss cold-spray study that cites it as "HG2018a
#     preprint, Extended Data Table 1" (presumably Hassani-Gangaraj et al., Acta Mater. 158
#     (2018) 430), there with T_m 933 K and T_ref 293 K; this project's reading guide quotes
#     it with T_m 916 K (the 1100 solidus, [1]).
#     Provenance, NOT checked against a primary copy: the numbers match, to rounding, the fit
#     to 1100-H12 sheet tension tests of Gupta, Iqbal & Sekhon, Int. J. Impact Eng. 32 (2006)
#     1921 (recalled there as A 148.361, B 345.513 MPa, n 0.183, C 0.001, but m 0.859 and
#     T_m 893 K; the cold-spray copies carry m 0.895, apparently transposed). That fit is, as
#     recalled, to a cold-worked sheet at low rates (no Hopkinson bar): A 148 MPa is above the
#     yield of every 1100 temper softer than H18 [1], so the set over-states the flow stress of
#     annealed powder at small strain. The material is named for the alloy of that fit, Al_1100.
# [F] CRC Handbook of Chemistry and Physics, enthalpy of fusion of the elements (as recalled):
#     Al 10.71 kJ/mol (pure Al; the alloy's is not known here).
# [V] Assael et al., 'Reference data for the density and viscosity of liquid aluminum and liquid
#     iron', J. Phys. Chem. Ref. Data 35 (2006) 285 (title page read in the stored public pages; the
#     correlation as recalled): log10(eta / mPa s) = -0.7324 + 803.49 / T, at T_m.
material Al_1100
  density               2710     # [1]
  youngs_modulus        69e9     # [1]
  poisson_ratio         0.33     # [1]
  specific_heat         904      # [1]
  thermal_conductivity  222      # [1] 1100-O
  melting_temperature   916      # [1] solidus of 1100; the T_m of the JC set as quoted in [2]
  latent_heat_fusion    397e3    # [F] 10.71 kJ/mol / 26.982 g/mol, pure Al
  melt_viscosity        0.0014   # [V] Pa s
  reference_temperature 293      # [2] (Gupta et al. and the cold-spray copies: 293 K)
  tensile_strength      90e6     # [1] UTS, 1100-O typical (annealed, as copper.mps)
  taylor_quinney        0.9      # common choice for metals (Taylor & Quinney 1934)
  johnson_cook          148.4e6 345.5e6 0.183 0.001 0.895 1.0   # [2] A B n C m rate0
  hardening             johnson_cook   # the law used ('fix mps/plastic hardening curve': the curve)
  # The multilinear curve tabulated from [2] at the reference rate and temperature,
  # sigma = A + B eps_p^n at eps_p = 0, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, as total strain
  # eps_p + sigma/E: derived, not a measured curve.
  curve 0.00215072  148.4e6
  curve 0.0143065   297.147e6
  curve 0.024598    317.264e6
  curve 0.0550448   348.091e6
  curve 0.105436    375.098e6
  curve 0.205881    405.757e6
  curve 0.506561    452.74e6
  curve 1.00716     493.9e6
  curve 2.00784     540.626e6
end
