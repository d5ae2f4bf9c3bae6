# X and reset (docs/verification.md): every Verilated build uses --x-initial
# unique and tb/tb_common.hpp seeds the initial values of unreset registers and
# memories with SPECVLA_XSEED (default 1, the seed of the whole quick suite).
# These runs repeat the reset, directed and a few random tests of each RTL block
# under x-seeds 2 and 3 with fewer random seeds, so the quick suite sees 3.
set(_xinit_cases
  "preproc|test_preproc_rtl|PreprocRtlL2.Directed:PreprocRtlL2.ResetMidStream:PreprocRtlL8.Directed:PreprocRtlL8.ResetMidStream|2"
  "pe|test_pe_array|PeArray/*.DirectedEdgeCases:PeArray/*.ResetMidLayer:PeArray/*.RandomLayersBubblesBackpressure|3"
  "state_predictor|test_state_predictor_rtl|StatePredictorDirected.*:StatePredictorRandom.ResetMidStream:StatePredictorRandom.CrossCheckManySeeds|3"
  "top|test_top|Top/*.ResetMidLayer:Top/*.RegistersAndBadConfig:Top/*.RandomLayersNoisyMemory|2")
foreach(_xs 2 3)
  foreach(_case IN LISTS _xinit_cases)
    string(REPLACE "|" ";" _f "${_case}")
    list(GET _f 0 _area)
    list(GET _f 1 _bin)
    list(GET _f 2 _filter)
    list(GET _f 3 _seeds)
    add_test(NAME xinit${_xs}_${_area} COMMAND ${_bin} --gtest_filter=${_filter})
    set_tests_properties(xinit${_xs}_${_area} PROPERTIES LABELS "quick;rtl;xinit;${_area}" TIMEOUT 900
      ENVIRONMENT "SPECVLA_XSEED=${_xs};SPECVLA_SEEDS=${_seeds}")
  endforeach()
endforeach()
