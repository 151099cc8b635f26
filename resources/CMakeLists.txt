# The preset scenarios (resources/scenarios/*.json) are compiled into the model library so that
# heavelab-cli and the GUI find them wherever they run; the files stay the single source.
# The preset registry's order (the CLI's `presets`, the GUI's menu): passive baseline, the
# active-compensation depth/formation grid, impedance sub, linear seal, literal k_h, irregular sea.
# Adding a preset: its JSON file in scenarios/ and its id here.
set(HEAVELAB_PRESETS P0 A1 A2 A3 A4 A5 A6 I1 I2 L1 K0 J1)
file(GLOB HEAVELAB_SCENARIO_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/*.json)
set(_listed "")
foreach(_id IN LISTS HEAVELAB_PRESETS)
  list(APPEND _listed ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/${_id}.json)
endforeach()
foreach(_f IN LISTS HEAVELAB_SCENARIO_FILES _listed)
  if(NOT _f IN_LIST _listed OR NOT EXISTS ${_f})
    message(FATAL_ERROR "resources: ${_f} must be both a file in resources/scenarios/ and an id "
                        "in HEAVELAB_PRESETS (resources/CMakeLists.txt)")
  endif()
endforeach()
list(JOIN HEAVELAB_PRESETS "," _order)
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/preset_data.cpp)
add_custom_command(
  OUTPUT ${_gen}
  COMMAND ${CMAKE_COMMAND} -DOUT=${_gen} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/scenarios
          -DORDER=${_order} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_scenarios.cmake
  DEPENDS ${HEAVELAB_SCENARIO_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_scenarios.cmake
          ${CMAKE_CURRENT_LIST_FILE}
  COMMENT "Embedding preset scenarios" VERBATIM)
# Training exercises and their model answers, embedded the same way (in file-name order).
file(GLOB HEAVELAB_EXERCISE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exercises/*.json)
file(GLOB HEAVELAB_ANSWER_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exercises/answers/*.json)
set(_genEx ${CMAKE_CURRENT_BINARY_DIR}/exercise_data.cpp)
set(_genAns ${CMAKE_CURRENT_BINARY_DIR}/exercise_answer_data.cpp)
add_custom_command(
  OUTPUT ${_genEx}
  COMMAND ${CMAKE_COMMAND} -DOUT=${_genEx} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/exercises
          -DFUNC=exerciseFiles -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_scenarios.cmake
  DEPENDS ${HEAVELAB_EXERCISE_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_scenarios.cmake
  COMMENT "Embedding exercises" VERBATIM)
add_custom_command(
  OUTPUT ${_genAns}
  COMMAND ${CMAKE_COMMAND} -DOUT=${_genAns} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/exercises/answers
          -DFUNC=exerciseAnswerFiles -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_scenarios.cmake
  DEPENDS ${HEAVELAB_ANSWER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_scenarios.cmake
  COMMENT "Embedding exercise answers" VERBATIM)
# The built-in vessels' heave RAO tables (vessels/*.csv, written by tools/vessel_rao_tables.py),
# read by the same reader as a user's RAO file.
file(GLOB HEAVELAB_VESSEL_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vessels/*.csv)
set(_genVessels ${CMAKE_CURRENT_BINARY_DIR}/vessel_data.cpp)
add_custom_command(
  OUTPUT ${_genVessels}
  COMMAND ${CMAKE_COMMAND} -DOUT=${_genVessels} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/vessels
          -DFUNC=vesselFiles -DEXT=csv -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_scenarios.cmake
  DEPENDS ${HEAVELAB_VESSEL_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_scenarios.cmake
  COMMENT "Embedding vessel RAO tables" VERBATIM)
add_library(heavelab_preset_data STATIC ${_gen} ${_genEx} ${_genAns} ${_genVessels})
set_target_properties(heavelab_preset_data PROPERTIES POSITION_INDEPENDENT_CODE ON)
