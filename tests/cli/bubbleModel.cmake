# denseBed bubble-model (tools/cli/commands/bubbleModel.cpp): numbers of models.md §5.3 / cases.md §8.4.
# Case 1 analytic values at U_o = 10/15/20 m/s, w = 14 mm, C_o = 1: t_det = 0.195/0.223/0.246 s,
# D_det = 0.186/0.244/0.296 m.
add_cli_test(bubbleModel.case1At15 "HarrisonLeung +1 +15 +[0-9.e-]+ +0\\.223[0-9]* +0\\.244" bubble-model
  --model HarrisonLeung --Uo 15)
add_cli_test(bubbleModel.defaultTableCase1 "0\\.19494.*0\\.18641.*0\\.22316.*0\\.24427.*0\\.24562.*0\\.29591" bubble-model)
add_cli_test(bubbleModel.defaultTableAllModels "HarrisonLeung.*Zenz.*CaramHsu.*Table 4\\.7" bubble-model)
add_cli_test(bubbleModel.case1IndependentOfDepth "HarrisonLeung +1 +20 +[0-9.e-]+ +0\\.2456" bubble-model
  --model HarrisonLeung --Uo 20 --depth 0.010 --umf 0.58)
add_cli_test(bubbleModel.zenzCsv "model,case,U_o\\[m/s\\],Q\\[m\\^3/s\\],t_det\\[s\\],D_det\\[m\\]\nZenz,2,15,0\\.00315,0\\.0939[0-9]*,0\\.0615" bubble-model
  --model Zenz --Uo 15 --csv)
add_cli_test(bubbleModel.caseAlias "CaramHsu +3 +15 " bubble-model --model Case3 --Uo 15)
add_cli_test(bubbleModel.subtractBackground "HarrisonLeung +1 +15 +0\\.002925 +0\\.2177" bubble-model
  --model HarrisonLeung --Uo 15 --background subtract)
add_cli_test(bubbleModel.help "--Uo u.*\\[m/s\\].*default 10,15,20.*--width w.*default 0\\.014.*--csv" bubble-model --help)
add_cli_fail_test(bubbleModel.unknownModel "unknown --model 'Davidson' \\(valid: HarrisonLeung, Zenz, CaramHsu" bubble-model
  --model Davidson)
add_cli_fail_test(bubbleModel.negativeVelocity "injectionVelocity = -3 is outside \\(0, inf\\)" bubble-model --Uo -3)
add_cli_fail_test(bubbleModel.zeroUmfForZenz "minFluidizationVelocity = 0 is outside \\(0, inf\\)" bubble-model
  --model Zenz --umf 0)
add_cli_fail_test(bubbleModel.unknownOption "unknown option --bogus" bubble-model --bogus 1)
add_cli_fail_test(bubbleModel.badBackground "--background expects 'keep' or 'subtract'" bubble-model --background none)
add_cli_fail_test(bubbleModel.notDetached "no detachment \\(S = R_b\\) before maxTime = 0\\.1 s" bubble-model
  --model HarrisonLeung --tmax 0.1)
add_cli_fail_test(bubbleModel.notANumber "option --Uo expects a number, got 'fast'" bubble-model --Uo fast)
