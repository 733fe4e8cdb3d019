# denseBed analyse (tools/cli/commands/analyse.cpp, tools/analysis): small committed inputs under
# tests/analysis/data with hand-checked numbers. bed.dump: 4 particles of 1.5 mm (type 1) and 4 of
# 2.5 mm (type 2); snapshot 1000: small at 10/14 mm, large at 2/2/2/6 mm: <h_1> = 12 mm, <h_2> = 3 mm;
# x_small by volume = 4*1.5^3/(4*1.5^3 + 4*2.5^3) = 0.177632, S_max = 2.21600, s = 3/1.21600 = 2.46711.
set(ana_data ${CMAKE_CURRENT_SOURCE_DIR}/../analysis/data)
add_cli_test(analyse.heights "1000 +8 +0\\.0075 +0\\.012 +0\\.003" analyse heights ${ana_data}/bed.dump)
add_cli_test(analyse.segregationCsv "0\\.01,0\\.012,0\\.003,0\\.177632,2\\.46711\n# segregation rate ds/dt = 246\\.711 1/s"
  analyse segregation ${ana_data}/bed.dump --small 1 --large 2 --dt 1e-5 --csv)
# Snapshot 0, one cell: v = (0.032236, 0, -0.032236) m/s from all particles (masses 2526 kg/m^3);
# type 1: sum |c - v|^2 / (3*4) = 0.0145086 m^2/s^2.
add_cli_test(analyse.temperatureCsv "\n0,1,4,6\\.47636e-08,0\\.0145086,6\\.47636e-08,0\\.0145086\n"
  analyse temperature ${ana_data}/bed.dump --csv)
# Ramp disc R = 10 mm on 1 mm cells: area pi R^2 = 3.1416e-4 m^2 (-0.2 %), D_eq 0.02 m (-0.1 %).
add_cli_test(analyse.bubblesGrid "0\\.1,0,316,0\\.000313492,0\\.0199788,0\\.02,0\\.02,nan,no"
  analyse bubbles ${ana_data}/bubble/0.1/alpha.air --grid 40,40,0,0.04,0,0.04 --csv)
add_cli_test(analyse.spectrumSine "1000 +0\\.01 +0\\.1 +2\\.5 +2\\.5 +150" analyse spectrum ${ana_data}/series.csv --column dp)
# --detrend: ramp_sine.csv is s = 0.1 + 0.04 t + 0.05 sin(2 pi 3 t), 1000 samples 0.01 s apart. With the
# mean removed (the default, also --detrend mean) the ramp's lowest bin (0.1 Hz) dominates; with the
# least-squares line removed the 3 Hz sine does, amplitude 0.05 (-0.07%). series.csv keeps 2.5 Hz.
add_cli_test(analyse.spectrumRampMean "1000 +0\\.01 +0\\.1 +0\\.1 +0\\.116667 +0\\.127324" analyse spectrum ${ana_data}/ramp_sine.csv --column s)
add_cli_test(analyse.spectrumRampDetrendMean "1000 +0\\.01 +0\\.1 +0\\.1 +0\\.116667 +0\\.127324"
  analyse spectrum ${ana_data}/ramp_sine.csv --column s --detrend mean)
add_cli_test(analyse.spectrumRampDetrendLinear "1000 +0\\.01 +0\\.1 +3 +3 +0\\.0499664"
  analyse spectrum ${ana_data}/ramp_sine.csv --column s --detrend linear)
add_cli_test(analyse.spectrumSineDetrendLinear "1000 +0\\.01 +0\\.1 +2\\.5 +2\\.5 +149\\.855"
  analyse spectrum ${ana_data}/series.csv --column dp --detrend linear)
add_cli_fail_test(analyse.spectrumBadDetrend "--detrend 'quadratic': expected none, mean or linear"
  analyse spectrum ${ana_data}/ramp_sine.csv --column s --detrend quadratic)
add_cli_test(analyse.render "wrote .*analyse-render\\.png \\(400 x 800 px, timestep 1000, 8 particles\\)"
  analyse render ${ana_data}/bed.dump --snapshot 1 --ppm 20000 --image ${CMAKE_CURRENT_BINARY_DIR}/analyse-render.png)
set_tests_properties(cli.analyse.render PROPERTIES FIXTURES_SETUP analyseRender)
# The render's DIA: <h_small> = 12 mm, <h_large> = 3 mm, as from the particles; x_small = 0.5: s = 1.5.
add_cli_test(analyse.diaOfRender "analyse-render\\.png +10x20 +0\\.012 +0\\.003 +0\\.734027 +1\\.5"
  analyse dia ${CMAKE_CURRENT_BINARY_DIR}/analyse-render.png --cell 40,40 --scale 5e-5 --xsmall 0.5)
set_tests_properties(cli.analyse.diaOfRender PROPERTIES FIXTURES_REQUIRED analyseRender)
foreach(what heights segregation temperature bubbles spectrum dia render)
  add_cli_test(analyse.help.${what} "usage: denseBed analyse ${what}" analyse ${what} --help)
endforeach()
add_cli_test(analyse.usage "what:.*heights.*segregation.*temperature.*bubbles.*spectrum.*dia.*render" analyse --help)
add_cli_fail_test(analyse.truncatedDump "truncated\\.dump:17: file ends early: expected 8 atom lines after 'ITEM: ATOMS' \\(line 9\\), got 7"
  analyse heights ${ana_data}/truncated.dump)
add_cli_fail_test(analyse.missingFile "nope\\.dump: cannot open the LIGGGHTS dump file" analyse heights ${ana_data}/nope.dump)
add_cli_fail_test(analyse.unknownQuantity "unknown quantity 'size' \\(valid: heights" analyse size ${ana_data}/bed.dump)
add_cli_fail_test(analyse.segregationNeedsTypes "option --small is required" analyse segregation ${ana_data}/bed.dump --large 2)
add_cli_fail_test(analyse.bubblesNeedGrid "give one of --mesh dir or --grid" analyse bubbles ${ana_data}/bubble/0.1/alpha.air)
add_cli_fail_test(analyse.bubblesWrongGrid "alpha\\.air: internalField has 1600 values, the mesh has 100 cells"
  analyse bubbles ${ana_data}/bubble/0.1/alpha.air --grid 10,10,0,0.04,0,0.04)
add_cli_fail_test(analyse.notAnImage "bed\\.dump: not a PNG or JPEG image" analyse dia ${ana_data}/bed.dump)
add_cli_fail_test(analyse.badCalibration "--calibration expects none, text, alternative or ternary, got 'fit'"
  analyse dia ${ana_data}/bed.dump --calibration fit)
add_cli_fail_test(analyse.temperatureNoFiles "expected at least one input file" analyse temperature --grid 2,1,1)

# Outputs: the heights table as an HDF5 series and a PNG plot; the spectrum of series.csv as an HDF5
# series read back by the spectrum itself (501 bins 0.1 Hz apart); bubble fields with their XDMF.
add_cli_test(analyse.heightsH5Plot "1000 +8 +0\\.0075 +0\\.012 +0\\.003"
  analyse heights ${ana_data}/bed.dump --h5 ${CMAKE_CURRENT_BINARY_DIR}/analyse-heights.h5 --plot ${CMAKE_CURRENT_BINARY_DIR}/analyse-heights.png)
set_tests_properties(cli.analyse.heightsH5Plot PROPERTIES FIXTURES_SETUP analyseHeightsOut)
add_test(NAME cli.analyse.plotIsPng COMMAND python3 -c
  "import sys; d = open(sys.argv[1], 'rb').read(); print('PNG', len(d) if d[:8] == bytes([137, 80, 78, 71, 13, 10, 26, 10]) else 'bad')"
  ${CMAKE_CURRENT_BINARY_DIR}/analyse-heights.png)
set_tests_properties(cli.analyse.plotIsPng PROPERTIES PASS_REGULAR_EXPRESSION "PNG [0-9][0-9][0-9][0-9]" LABELS cli FIXTURES_REQUIRED analyseHeightsOut)
add_cli_test(analyse.spectrumH5 "1000 +0\\.01 +0\\.1 +2\\.5 +2\\.5 +150"
  analyse spectrum ${ana_data}/series.csv --column dp --h5 ${CMAKE_CURRENT_BINARY_DIR}/analyse-spectrum.h5)
set_tests_properties(cli.analyse.spectrumH5 PROPERTIES FIXTURES_SETUP analyseSpectrumOut)
add_cli_test(analyse.spectrumOfH5 "501 +0\\.1 "
  analyse spectrum ${CMAKE_CURRENT_BINARY_DIR}/analyse-spectrum.h5 --time frequency[Hz] --column amplitude)
set_tests_properties(cli.analyse.spectrumOfH5 PROPERTIES FIXTURES_REQUIRED analyseSpectrumOut)
add_cli_test(analyse.bubblesH5 "0\\.1 +0 +316 +0\\.000313492"
  analyse bubbles ${ana_data}/bubble/0.1/alpha.air --grid 40,40,0,0.04,0,0.04 --h5 ${CMAKE_CURRENT_BINARY_DIR}/analyse-bubbles.h5)
set_tests_properties(cli.analyse.bubblesH5 PROPERTIES FIXTURES_SETUP analyseBubblesOut)
add_test(NAME cli.analyse.bubblesXdmf COMMAND python3 -c
  "import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); print('attributes', sorted(a.get('Name') for a in r.iter('Attribute')), 'times', [t.get('Value') for t in r.iter('Time')])"
  ${CMAKE_CURRENT_BINARY_DIR}/analyse-bubbles.xmf)
set_tests_properties(cli.analyse.bubblesXdmf PROPERTIES PASS_REGULAR_EXPRESSION "attributes \\['alpha.air', 'bubble'\\] times \\['0.1'\\]"
  LABELS cli FIXTURES_REQUIRED analyseBubblesOut)
add_cli_fail_test(analyse.bubbleOptionNeedsBubbles "--bubble-window needs --bubbles" analyse dia ${ana_data}/bed.dump --bubble-window 20)
add_cli_fail_test(analyse.ternaryNeedsMedium "--calibration ternary needs --medium" analyse dia ${ana_data}/bed.dump --calibration ternary)
