# Calibrated loss parameters (docs/model/calibration.md). Regenerate with the command below;
# a case table applies `overrides` (settings keys, values with units) with `calibration: <this file>`.
command: belt_sim calibrate --case data/table4.yaml --out data/calibration --no-plot -j2 -q
version: vbeltcore 0.1.0 (git 75ad84d5df85-dirty)
case_table: data/table4.yaml
overrides:
  loss_model.loss_factor: 0.5966222970219619
  loss_model.loss_factor_exponent: 0.39226061738981427
  loss_model.wlf_c1: 0
  loss_model.flank_slip_coefficient: 1
  loss_model.radial_stiffness: 199584500.631679 N/m^2
parameters:
  - key: loss_model.loss_factor
    value: 0.5966222970219619
    standard_error: 0.5676052886835489
    initial: 0.4
    bounds: [0.01, 2]
    at_bound: false
  - key: loss_model.loss_factor_exponent
    value: 0.39226061738981427
    standard_error: 1.3656583640692375
    initial: 0.1
    bounds: [0, 1]
    at_bound: false
  - key: loss_model.wlf_c1
    value: 0
    standard_error: 11.686742641181336
    initial: 6.84
    bounds: [0, 20]
    at_bound: true
  - key: loss_model.flank_slip_coefficient
    value: 1
    standard_error: 1.4068742840851094
    initial: 0.15
    bounds: [0, 1]
    at_bound: true
  - key: loss_model.radial_stiffness
    value: 199584500.631679 N/m^2
    standard_error: 753143755.5294935 N/m^2
    initial: 5e+07 N/m^2
    bounds: [1e+06 N/m^2, 1e+09 N/m^2]
    at_bound: false
correlation:
  - [1, -0.9853, -0.9067, 0, 0]
  - [-0.9853, 1, 0.9451, -0, -0]
  - [-0.9067, 0.9451, 1, 0, 0]
  - [0, 0, 0, 1, 0.9872]
  - [0, 0, 0, 0.9872, 1]
fit:
  weights: {internal: 1, external_total: 1, per_pulley: 0}
  residuals: 20
  dof: 15
  cost: 1.5962911
  residual_variance: 0.21283881
  rms_relative_residual: 0.39953612
  iterations: 58
  converged: true
  solver: "Ceres Solver Report: Iterations: 58, Initial cost: 3.575190e+00, Final cost: 1.596291e+00, Termination: CONVERGENCE"
consistency:
  - "internal loss at 600 rpm, 0 N m: 151.39 W interpolated from the zero-load cases {1,2,3,4,5}, 146.73 W extrapolated from the loaded cases {6,7,8,9,10} (ratio 1.03): consistent"
  - "total external loss at 600 rpm, 0 N m: 45.12 W interpolated from the zero-load cases {1,2,3,4,5}, 22.35 W extrapolated from the loaded cases {6,7,8,9,10} (ratio 2.02): INCONSISTENT"
  - "external loss of driving at 600 rpm, 0 N m: 27.21 W interpolated from the zero-load cases {1,2,3,4,5}, 10.45 W extrapolated from the loaded cases {6,7,8,9,10} (ratio 2.60): INCONSISTENT"
  - "external loss of driven2 at 600 rpm, 0 N m: 9.23 W interpolated from the zero-load cases {1,2,3,4,5}, 2.39 W extrapolated from the loaded cases {6,7,8,9,10} (ratio 3.85): INCONSISTENT"
  - "external loss of idler at 600 rpm, 0 N m: 7.56 W interpolated from the zero-load cases {1,2,3,4,5}, 8.38 W extrapolated from the loaded cases {6,7,8,9,10} (ratio 0.90): consistent"
flagged_cases:
  - {case: 8, reason: "total external leave-one-out error +92.9 % is 47.0 robust SD from the other cases' (median -70.1 %, SD 3.5 %)"}
  - {case: 9, reason: "total external leave-one-out error +62.3 % is 34.3 robust SD from the other cases' (median -73.2 %, SD 3.9 %)"}
  - {case: 10, reason: "total external leave-one-out error +46.7 % is 26.4 robust SD from the other cases' (median -74.4 %, SD 4.6 %)"}
cases:
  - id: 1
    reference:
      internal: 54.93 W
      external_total: 25.089999999999996 W
      external: {driving: 12.22 W, tensioner: 0.19 W, driven2: 4.99 W, idler: 7.31 W, driven1: 0.38 W}
    fit:
      internal: 57.26439891127558 W
      external_total: 5.64758375186765 W
      external: {driving: 2.90425476989495 W, tensioner: 0.0031454790218622248 W, driven2: 1.8347533816584418 W, idler: 0.00025931845083194873 W, driven1: 0.905170802841564 W}
    leave_one_out:
      internal: 57.26674226374315 W
      external_total: 5.6480565966509975 W
      external: {driving: 2.9044979453846045 W, tensioner: 0.0031454790218622248 W, driven2: 1.8349070906954044 W, idler: 0.00025931845083194873 W, driven1: 0.9052467630982949 W}
    leave_one_out_error: {internal: 0.042540365, external_total: -0.77488814}
    flagged: false
  - id: 2
    reference:
      internal: 115.72 W
      external_total: 36.9 W
      external: {driving: 21.14 W, tensioner: 0.13 W, driven2: 7.84 W, idler: 7.33 W, driven1: 0.46 W}
    fit:
      internal: 116.61544092437745 W
      external_total: 9.448846090191239 W
      external: {driving: 4.856677938704075 W, tensioner: 0.0053721559225778604 W, driven2: 3.0645655475876126 W, idler: 0.0004533201341950035 W, driven1: 1.52177712784278 W}
    leave_one_out:
      internal: 116.61972824278548 W
      external_total: 9.449446178641624 W
      external: {driving: 4.8569864096839925 W, tensioner: 0.0053721559225778604 W, driven2: 3.064760279158269 W, idler: 0.0004533201341950035 W, driven1: 1.5218740137425892 W}
    leave_one_out_error: {internal: 0.0077750453, external_total: -0.74391745}
    flagged: false
  - id: 3
    reference:
      internal: 187.07 W
      external_total: 53.349999999999994 W
      external: {driving: 33.28 W, tensioner: 0.16 W, driven2: 10.62 W, idler: 7.78 W, driven1: 1.51 W}
    fit:
      internal: 186.29640010495925 W
      external_total: 13.27747169792658 W
      external: {driving: 6.821872070375689 W, tensioner: 0.007604822228666522 W, driven2: 4.299114637220969 W, idler: 0.0007710085540053189 W, driven1: 2.14810915954725 W}
    leave_one_out:
      internal: 186.3040382194086 W
      external_total: 13.278367800477392 W
      external: {driving: 6.822332538589253 W, tensioner: 0.007604822228666522 W, driven2: 4.299404904672092 W, idler: 0.0007710085540053189 W, driven1: 2.1482545264333766 W}
    leave_one_out_error: {internal: -0.0040945196, external_total: -0.75110838}
    flagged: false
  - id: 4
    reference:
      internal: 260.63 W
      external_total: 69.85 W
      external: {driving: 44.47 W, tensioner: 0.13 W, driven2: 13.84 W, idler: 9.06 W, driven1: 2.35 W}
    fit:
      internal: 264.3395335862394 W
      external_total: 17.12954198390236 W
      external: {driving: 8.79859449271062 W, tensioner: 0.010004787945152943 W, driven2: 5.536704754915995 W, idler: 0.0012230397135726881 W, driven1: 2.783014908617018 W}
    leave_one_out:
      internal: 264.3739270737112 W
      external_total: 17.130767169841697 W
      external: {driving: 8.799223905252928 W, tensioner: 0.010004787945152943 W, driven2: 5.537100888793897 W, idler: 0.0012230397135726881 W, driven1: 2.783214548136149 W}
    leave_one_out_error: {internal: 0.014364912, external_total: -0.75474922}
    flagged: false
  - id: 5
    reference:
      internal: 374.85 W
      external_total: 91.66 W
      external: {driving: 62.14 W, tensioner: 0.46 W, driven2: 18.99 W, idler: 7.83 W, driven1: 2.24 W}
    fit:
      internal: 349.54090066442905 W
      external_total: 20.999107501787737 W
      external: {driving: 10.784516205972965 W, tensioner: 0.012554478097861357 W, driven2: 6.775505633078692 W, idler: 0.0017940124246942752 W, driven1: 3.4247371722135242 W}
    leave_one_out:
      internal: 347.41214179974884 W
      external_total: 20.98511366631279 W
      external: {driving: 10.777328611951443 W, tensioner: 0.012554478097861357 W, driven2: 6.770989332286077 W, idler: 0.0017940124246942752 W, driven1: 3.4224472315527157 W}
    leave_one_out_error: {internal: -0.073196901, external_total: -0.77105484}
    flagged: false
  - id: 6
    reference:
      internal: 147.89 W
      external_total: 27.72 W
      external: {driving: 13.55 W, tensioner: 0.14 W, driven2: 4.92 W, idler: 8.15 W, driven1: 0.96 W}
    fit:
      internal: 150.2556043774104 W
      external_total: 17.742109919616517 W
      external: {driving: 8.655601231651483 W, tensioner: 0.006313054852060555 W, driven2: 5.508871117306207 W, idler: 0.0026148513402951875 W, driven1: 3.5687096644664695 W}
    leave_one_out:
      internal: 150.266149224979 W
      external_total: 17.74228529960116 W
      external: {driving: 8.655687120303911 W, tensioner: 0.006313054852060555 W, driven2: 5.5089250786837605 W, idler: 0.0026148513402951875 W, driven1: 3.5687451944211315 W}
    leave_one_out_error: {internal: 0.016067004, external_total: -0.35994642}
    flagged: false
  - id: 7
    reference:
      internal: 148.29 W
      external_total: 36.43 W
      external: {driving: 20.19 W, tensioner: 0.15 W, driven2: 6.71 W, idler: 8.39 W, driven1: 0.99 W}
    fit:
      internal: 150.33116634842725 W
      external_total: 32.2684370646935 W
      external: {driving: 15.049226512854599 W, tensioner: 0.006360936969643859 W, driven2: 9.931715650444323 W, idler: 0.015518195909346156 W, driven1: 7.265615768515586 W}
    leave_one_out:
      internal: 150.3417373180751 W
      external_total: 32.275021685638116 W
      external: {driving: 15.05236558479564 W, tensioner: 0.006360936969643859 W, driven2: 9.9336824068913 W, idler: 0.015518195909346156 W, driven1: 7.267094561072184 W}
    leave_one_out_error: {internal: 0.013835979, external_total: -0.11405376}
    flagged: false
  - id: 8
    reference:
      internal: 150.59 W
      external_total: 44.580000000000005 W
      external: {driving: 26.44 W, tensioner: 0.16 W, driven2: 9.16 W, idler: 7.89 W, driven1: 0.93 W}
    fit:
      internal: 150.66039145602562 W
      external_total: 48.579377152438084 W
      external: {driving: 22.153149642262775 W, tensioner: 0.006457591165520277 W, driven2: 15.193975230550802 W, idler: 0.040635443441566804 W, driven1: 11.185159245017424 W}
    leave_one_out:
      internal: 150.72506641022588 W
      external_total: 49.562056470543816 W
      external: {driving: 22.62043251222314 W, tensioner: 0.006457591165520277 W, driven2: 15.486481117896036 W, idler: 0.040635443441566804 W, driven1: 11.408049805817557 W}
    leave_one_out_error: {internal: 0.00089691487, external_total: 0.11175542}
    flagged: true
  - id: 9
    reference:
      internal: 151.91 W
      external_total: 54.25000000000001 W
      external: {driving: 32.53 W, tensioner: 0.17 W, driven2: 12.84 W, idler: 7.75 W, driven1: 0.96 W}
    fit:
      internal: 151.2430602849476 W
      external_total: 66.59043847922808 W
      external: {driving: 29.93401193101452 W, tensioner: 0.006542903305159373 W, driven2: 21.257128531882834 W, idler: 0.0777940688215079 W, driven1: 15.314961044204058 W}
    leave_one_out:
      internal: 151.249405428999 W
      external_total: 70.32069640494771 W
      external: {driving: 31.714532492683063 W, tensioner: 0.006542903305159373 W, driven2: 22.371199126529937 W, idler: 0.0777940688215079 W, driven1: 16.15062781360804 W}
    leave_one_out_error: {internal: -0.0043485917, external_total: 0.29623404}
    flagged: true
  - id: 10
    reference:
      internal: 153.5 W
      external_total: 65.5 W
      external: {driving: 39.26 W, tensioner: 0.16 W, driven2: 17.53 W, idler: 7.63 W, driven1: 0.92 W}
    fit:
      internal: 152.0790299677677 W
      external_total: 86.30686033695187 W
      external: {driving: 38.407746521403 W, tensioner: 0.006637035380404679 W, driven2: 28.109325875235832 W, idler: 0.12813403256923026 W, driven1: 19.655016872363383 W}
    leave_one_out:
      internal: 151.99298767863075 W
      external_total: 96.09031954751974 W
      external: {driving: 43.10503027404033 W, tensioner: 0.006637035380404679 W, driven2: 31.047502630966726 W, idler: 0.12813403256923026 W, driven1: 21.803015574563034 W}
    leave_one_out_error: {internal: -0.0098176698, external_total: 0.46702778}
    flagged: true
timing: {prepare: 5.959528844 s, fit: 0.688018035 s, leave_one_out: 19.954361717 s}
