# Calibrated loss parameters (docs/model/calibration.md). Regenerate with the command below;
# a case table applies `overrides` (settings keys, values with units) with `calibration: <this file>`.
command: belt_sim calibrate --case data/table4.yaml --out data/calibration --no-plot -j2 -q
version: vbeltcore 0.1.0 (git a6e0ffd7fc0d-dirty)
case_table: data/table4.yaml
overrides:
  loss_model.loss_factor: 0.5649218843824363
  loss_model.loss_factor_exponent: 0.45351837999624584
  loss_model.distortion_coefficient: 0.29617405659271323
  loss_model.radial_stiffness: 1e+09 N/m^2
parameters:
  - key: loss_model.loss_factor
    value: 0.5649218843824363
    standard_error: 0.04090181493097014
    initial: 0.4
    bounds: [0.01, 2]
    at_bound: false
  - key: loss_model.loss_factor_exponent
    value: 0.45351837999624584
    standard_error: 0.07695050348941969
    initial: 0.1
    bounds: [0, 1]
    at_bound: false
  - key: loss_model.distortion_coefficient
    value: 0.29617405659271323
    standard_error: 0.01073065364541444
    initial: 0.3
    bounds: [0, 5]
    at_bound: false
  - key: loss_model.radial_stiffness
    value: 1e+09 N/m^2
    standard_error: 0 N/m^2
    initial: 5e+07 N/m^2
    bounds: [1e+06 N/m^2, 1e+09 N/m^2]
    at_bound: true
correlation:
  - [1, -0.941, 0, 0]
  - [-0.941, 1, 0, 0]
  - [0, 0, 1, 0]
  - [0, 0, 0, 1]
fit:
  weights: {internal: 1, external_total: 1, per_pulley: 0}
  robust_scale: 0.1
  loss_temperature: reference
  residuals: 20
  dof: 17
  cost: 0.048865794
  residual_variance: 0.005748917
  rms_relative_error: 0.17579028
  iterations: 50
  converged: true
  solver: "Ceres Solver Report: Iterations: 50, Initial cost: 2.580327e-01, Final cost: 4.886579e-02, Termination: CONVERGENCE"
consistency:
  - "internal loss at 600 rpm, 0 N m: 151.39 W interpolated from the zero-load cases {1,2,3,4,5}, 146.73 W extrapolated from the loaded cases {6,7,8,9,10} (ratio 1.03): consistent"
  - "total external loss at 600 rpm, 0 N m: 45.12 W interpolated from the zero-load cases {1,2,3,4,5}, 22.35 W extrapolated from the loaded cases {6,7,8,9,10} (ratio 2.02): INCONSISTENT"
  - "external loss of driving at 600 rpm, 0 N m: 27.21 W interpolated from the zero-load cases {1,2,3,4,5}, 10.45 W extrapolated from the loaded cases {6,7,8,9,10} (ratio 2.60): INCONSISTENT"
  - "external loss of driven2 at 600 rpm, 0 N m: 9.23 W interpolated from the zero-load cases {1,2,3,4,5}, 2.39 W extrapolated from the loaded cases {6,7,8,9,10} (ratio 3.85): INCONSISTENT"
  - "external loss of idler at 600 rpm, 0 N m: 7.56 W interpolated from the zero-load cases {1,2,3,4,5}, 8.38 W extrapolated from the loaded cases {6,7,8,9,10} (ratio 0.90): consistent"
flagged_cases:
  - {case: 4, reason: "internal leave-one-out error +5.3 % is 5.7 robust SD from the other cases' (median -0.4 %, SD 1.0 %)"}
  - {case: 6, reason: "total external leave-one-out error +68.6 % is 6.4 robust SD from the other cases' (median -0.5 %, SD 10.7 %)"}
  - {case: 7, reason: "total external leave-one-out error +35.3 % is 3.2 robust SD from the other cases' (median -0.3 %, SD 11.1 %)"}
cases:
  - id: 1
    reference:
      internal: 54.93 W
      external_total: 25.089999999999996 W
      external: {driving: 12.22 W, tensioner: 0.19 W, driven2: 4.99 W, idler: 7.31 W, driven1: 0.38 W}
    fit:
      internal: 54.76501173891118 W
      external_total: 22.77886330269699 W
      external: {driving: 11.744266573364484 W, tensioner: 0.0031454790218622248 W, driven2: 7.415214366590547 W, idler: 0.00025931845083194873 W, driven1: 3.6159775652692643 W}
    leave_one_out:
      internal: 54.49048763709038 W
      external_total: 22.40188541416442 W
      external: {driving: 11.549882009457285 W, tensioner: 0.0031454790218622248 W, driven2: 7.292468820456226 W, idler: 0.00025931845083194873 W, driven1: 3.55612978677821 W}
    leave_one_out_error: {internal: -0.0080013174, external_total: -0.10713888}
    flagged: false
  - id: 2
    reference:
      internal: 115.72 W
      external_total: 36.9 W
      external: {driving: 21.14 W, tensioner: 0.13 W, driven2: 7.84 W, idler: 7.33 W, driven1: 0.46 W}
    fit:
      internal: 115.07063042336026 W
      external_total: 37.969143649502165 W
      external: {driving: 19.57565109149228 W, tensioner: 0.0053721559225778604 W, driven2: 12.35956923052446 W, idler: 0.0004533201341950035 W, driven1: 6.02809785142865 W}
    leave_one_out:
      internal: 114.96583327896847 W
      external_total: 38.46964523294068 W
      external: {driving: 19.83372931037739 W, tensioner: 0.0053721559225778604 W, driven2: 12.522534598173454 W, idler: 0.0004533201341950035 W, driven1: 6.107555848333054 W}
    leave_one_out_error: {internal: -0.0065171683, external_total: 0.042537811}
    flagged: false
  - id: 3
    reference:
      internal: 187.07 W
      external_total: 53.349999999999994 W
      external: {driving: 33.28 W, tensioner: 0.16 W, driven2: 10.62 W, idler: 7.78 W, driven1: 1.51 W}
    fit:
      internal: 187.65682715276793 W
      external_total: 53.16584169766427 W
      external: {driving: 27.410055280083288 W, tensioner: 0.007604822228666522 W, driven2: 17.305715203887075 W, idler: 0.0007710085540053189 W, driven1: 8.441695382911233 W}
    leave_one_out:
      internal: 187.72511147475208 W
      external_total: 53.0851333643717 W
      external: {driving: 27.368438902444215 W, tensioner: 0.007604822228666522 W, driven2: 17.27943623965883 W, idler: 0.0007710085540053189 W, driven1: 8.428882391485985 W}
    leave_one_out_error: {internal: 0.003501959, external_total: -0.0049646979}
    flagged: false
  - id: 4
    reference:
      internal: 260.63 W
      external_total: 69.85 W
      external: {driving: 44.47 W, tensioner: 0.13 W, driven2: 13.84 W, idler: 9.06 W, driven1: 2.35 W}
    fit:
      internal: 270.40079662228146 W
      external_total: 68.36888326851891 W
      external: {driving: 35.24764528140717 W, tensioner: 0.010004787945152943 W, driven2: 22.25336342074317 W, idler: 0.0012230397135726881 W, driven1: 10.856646738709848 W}
    leave_one_out:
      internal: 273.81751090897114 W
      external_total: 67.69098384580892 W
      external: {driving: 34.89809378869399 W, tensioner: 0.010004787945152943 W, driven2: 22.032636589287403 W, idler: 0.0012230397135726881 W, driven1: 10.749025640168796 W}
    leave_one_out_error: {internal: 0.050598592, external_total: -0.030909322}
    flagged: true
  - id: 5
    reference:
      internal: 374.85 W
      external_total: 91.66 W
      external: {driving: 62.14 W, tensioner: 0.46 W, driven2: 18.99 W, idler: 7.83 W, driven1: 2.24 W}
    fit:
      internal: 361.97824282378684 W
      external_total: 83.58068242358996 W
      external: {driving: 43.09040653136683 W, tensioner: 0.012554478097861357 W, driven2: 27.203186309778168 W, idler: 0.0017940124246942752 W, driven1: 13.27274109192242 W}
    leave_one_out:
      internal: 353.72266456951706 W
      external_total: 82.19146005550547 W
      external: {driving: 42.37406906860103 W, tensioner: 0.012554478097861357 W, driven2: 26.750849810848965 W, idler: 0.0017940124246942752 W, driven1: 13.052192685532914 W}
    leave_one_out_error: {internal: -0.056362106, external_total: -0.10330068}
    flagged: false
  - id: 6
    reference:
      internal: 147.89 W
      external_total: 27.72 W
      external: {driving: 13.55 W, tensioner: 0.14 W, driven2: 4.92 W, idler: 8.15 W, driven1: 0.96 W}
    fit:
      internal: 149.9088226138948 W
      external_total: 46.353141843552365 W
      external: {driving: 23.81995858381744 W, tensioner: 0.006313054852060555 W, driven2: 15.101223413606764 W, idler: 0.0026148513402951875 W, driven1: 7.423031939935807 W}
    leave_one_out:
      internal: 150.15494316227534 W
      external_total: 46.731767751293525 W
      external: {driving: 24.015192930974308 W, tensioner: 0.006313054852060555 W, driven2: 15.224505561552363 W, idler: 0.0026148513402951875 W, driven1: 7.483141352574499 W}
    leave_one_out_error: {internal: 0.015315053, external_total: 0.68585021}
    flagged: true
  - id: 7
    reference:
      internal: 148.29 W
      external_total: 36.43 W
      external: {driving: 20.19 W, tensioner: 0.15 W, driven2: 6.71 W, idler: 8.39 W, driven1: 0.99 W}
    fit:
      internal: 149.9302771112663 W
      external_total: 48.65866763892453 W
      external: {driving: 24.70481416811869 W, tensioner: 0.006360936969643859 W, driven2: 16.070382218823166 W, idler: 0.015518195909346156 W, driven1: 7.8615921191036815 W}
    leave_one_out:
      internal: 150.12439926691505 W
      external_total: 49.093815453424455 W
      external: {driving: 24.929193424116967 W, tensioner: 0.006360936969643859 W, driven2: 16.21206813135205 W, idler: 0.015518195909346156 W, driven1: 7.930674765076452 W}
    leave_one_out_error: {internal: 0.01237035, external_total: 0.34762052}
    flagged: true
  - id: 8
    reference:
      internal: 150.59 W
      external_total: 44.580000000000005 W
      external: {driving: 26.44 W, tensioner: 0.16 W, driven2: 9.16 W, idler: 7.89 W, driven1: 0.93 W}
    fit:
      internal: 150.1903454024075 W
      external_total: 51.81250936885548 W
      external: {driving: 25.82004017416916 W, tensioner: 0.006457591165520277 W, driven2: 17.575913847861568 W, idler: 0.040635443441566804 W, driven1: 8.369462312217664 W}
    leave_one_out:
      internal: 150.14181589034013 W
      external_total: 52.6062024916961 W
      external: {driving: 26.21565551720684 W, tensioner: 0.006457591165520277 W, driven2: 17.824335209312437 W, idler: 0.040635443441566804 W, driven1: 8.519118730569737 W}
    leave_one_out_error: {internal: -0.0029761877, external_total: 0.18004043}
    flagged: false
  - id: 9
    reference:
      internal: 151.91 W
      external_total: 54.25000000000001 W
      external: {driving: 32.53 W, tensioner: 0.17 W, driven2: 12.84 W, idler: 7.75 W, driven1: 0.96 W}
    fit:
      internal: 150.68877916037636 W
      external_total: 55.78136692644472 W
      external: {driving: 27.158264186938403 W, tensioner: 0.006542903305159373 W, driven2: 19.597282160319235 W, idler: 0.0777940688215079 W, driven1: 8.941483607060414 W}
    leave_one_out:
      internal: 150.5431696573266 W
      external_total: 57.342386398630566 W
      external: {driving: 27.918626583583624 W, tensioner: 0.006542903305159373 W, driven2: 20.07207917982271 W, idler: 0.0777940688215079 W, driven1: 9.267343663097567 W}
    leave_one_out_error: {internal: -0.0089976324, external_total: 0.057002514}
    flagged: false
  - id: 10
    reference:
      internal: 153.5 W
      external_total: 65.5 W
      external: {driving: 39.26 W, tensioner: 0.16 W, driven2: 17.53 W, idler: 7.63 W, driven1: 0.92 W}
    fit:
      internal: 151.42540302901364 W
      external_total: 60.57476660520149 W
      external: {driving: 28.736998147753 W, tensioner: 0.006637035380404679 W, driven2: 22.1249091325115 W, idler: 0.12813403256923026 W, driven1: 9.578088256987353 W}
    leave_one_out:
      internal: 151.27426423789217 W
      external_total: 60.42939779541402 W
      external: {driving: 28.66204029596429 W, tensioner: 0.006637035380404679 W, driven2: 22.07757645202534 W, idler: 0.12813403256923026 W, driven1: 9.555009979474754 W}
    leave_one_out_error: {internal: -0.014499907, external_total: -0.077413774}
    flagged: false
timing: {prepare: 5.599834971 s, fit: 0.360652431 s, leave_one_out: 4.641933088 s}
