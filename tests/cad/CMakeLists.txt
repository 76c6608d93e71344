# nsc import (renderer/cad/) judged by OpenCASCADE itself: cad_check compares an import with the
# file's faces (tests/cad/cad_check.cpp); cad_oracle answers inside/outside and ray-cast
# questions (tests/cad/cad_oracle.cpp), and cad_compare holds nsc's trim test and AOV depth
# against OpenCASCADE's answers (tests/cad/cad_compare.cpp).
# The writer's unit test (and the tests' reader of its output), without OpenCASCADE.
set(NSC_CAD_TESTS ${NSC_ROOT}/renderer/cad/inc_writer_test.cpp)
add_executable(nsc_cad_tests ${NSC_CAD_TESTS} inc_reader.cpp)
target_link_libraries(nsc_cad_tests PRIVATE nsc_cad_writer nsc_warnings Catch2::Catch2WithMain)
nsc_add_catch_tests(nsc_cad_tests unit.cad SOURCES ${NSC_CAD_TESTS} LABELS unit
                    ENVIRONMENT "${NSC_TEST_ENV}")

if(NOT TARGET nsc_cad)
  return()
endif()
add_library(nsc_cad_test_support STATIC inc_reader.cpp occt_faces.cpp trim_eval.cpp)
target_include_directories(nsc_cad_test_support PUBLIC ${NSC_ROOT})
target_link_libraries(nsc_cad_test_support PUBLIC OCCT::OCCT PRIVATE nsc_warnings)

# Unit tests of the module's code that needs OpenCASCADE.
set(NSC_CAD_OCCT_TESTS ${NSC_ROOT}/renderer/cad/extend_domain_test.cpp)
add_executable(nsc_cad_occt_tests ${NSC_CAD_OCCT_TESTS} ${NSC_ROOT}/renderer/cad/extend_domain.cpp)
target_include_directories(nsc_cad_occt_tests PRIVATE ${NSC_ROOT})
target_link_libraries(nsc_cad_occt_tests PRIVATE OCCT::OCCT nsc_warnings Catch2::Catch2WithMain)
nsc_add_catch_tests(nsc_cad_occt_tests unit.cad SOURCES ${NSC_CAD_OCCT_TESTS} LABELS unit
                    ENVIRONMENT "${NSC_TEST_ENV}")

add_executable(cad_check cad_check.cpp)
target_link_libraries(cad_check PRIVATE nsc_cad_test_support nsc_render nsc_warnings)

set(NSC_CAD_DATA ${NSC_ROOT}/tests/data/cad)
foreach(model NIST_MBE_PMI_11.stp NIST_MBE_PMI_1.stp hammer.iges)
  string(REGEX REPLACE "\\.[a-z]+$" "" stem ${model})
  add_test(NAME cad.import.${stem}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/import_test.sh $<TARGET_FILE:nsc>
                   $<TARGET_FILE:cad_check> $<TARGET_FILE:cad_compare>
                   ${NSC_CAD_DATA}/${model})
  set_tests_properties(cad.import.${stem} PROPERTIES LABELS cad ENVIRONMENT "${NSC_E2E_ENV}")
endforeach()

# A STEP assembly written by OpenCASCADE at test time: placements, names, colours.
find_library(NSC_OCCT_TKPRIM TKPrim)
find_library(NSC_OCCT_TKBO TKBO)
if(NSC_OCCT_TKPRIM AND NSC_OCCT_TKBO)
  add_executable(cad_make_assembly make_assembly.cpp)
  target_link_libraries(cad_make_assembly PRIVATE OCCT::OCCT ${NSC_OCCT_TKPRIM} ${NSC_OCCT_TKBO}
                        nsc_warnings)
  add_test(NAME cad.assembly
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/assembly_test.sh $<TARGET_FILE:nsc>
                   $<TARGET_FILE:cad_make_assembly> $<TARGET_FILE:cad_check>)
  set_tests_properties(cad.assembly PROPERTIES LABELS cad ENVIRONMENT "${NSC_E2E_ENV}")
endif()

# The command line: malformed and missing files, usage, the module kept out of other commands.
add_test(NAME cad.cli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:nsc> ${NSC_CAD_DATA})
set_tests_properties(cad.cli PROPERTIES LABELS cad ENVIRONMENT "${NSC_E2E_ENV}")

# The oracle for nsc's own trim test and AOV depth: here its own test, on the smallest part,
# answering both questions.
add_executable(cad_oracle cad_oracle.cpp)
target_link_libraries(cad_oracle PRIVATE nsc_cad_test_support nsc_warnings)
# nsc's trim test and AOV depth against the oracle (tests/cad/cad_compare.cpp).
add_executable(cad_compare cad_compare.cpp)
target_link_libraries(cad_compare PRIVATE nsc_cad_test_support nsc_render nsc_image nsc_warnings)
add_dependencies(cad_compare nsc_exr)
add_test(NAME cad.oracle
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/oracle_test.sh $<TARGET_FILE:nsc>
                 $<TARGET_FILE:cad_oracle> ${NSC_CAD_DATA}/NIST_MBE_PMI_11.stp)
set_tests_properties(cad.oracle PROPERTIES LABELS cad ENVIRONMENT "${NSC_E2E_ENV}")

# Camera rays through the imported NIST parts and the hammer at 96x96: nsc's AOV depth (seedmap and clip)
# against cad_oracle depth (tests/cad/depth_test.sh; docs/cad.md, "The oracle's measurements").
foreach(view "NIST_MBE_PMI_11.stp 30,40,-50 0,0,0 45" "NIST_MBE_PMI_1.stp 500,600,-700 0,0,60 50"
        "hammer.iges 40000,19000,6000 -4000,19000,6000 30")
  separate_arguments(view)
  list(GET view 0 model)
  string(REGEX REPLACE "\\.[a-z]+$" "" stem ${model})
  list(GET view 1 location)
  list(GET view 2 look_at)
  list(GET view 3 angle)
  add_test(NAME cad.depth.${stem}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/depth_test.sh $<TARGET_FILE:nsc>
                   $<TARGET_FILE:cad_oracle> $<TARGET_FILE:cad_compare> ${NSC_CAD_DATA}/${model}
                   96 ${location} ${look_at} ${angle})
  set_tests_properties(cad.depth.${stem} PROPERTIES LABELS cad ENVIRONMENT "${NSC_E2E_ENV}")
endforeach()
