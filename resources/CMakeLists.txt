# The preset scenarios (resources/scenarios/*.json) are compiled into the model library so that
# heavelab-cli and the GUI find them wherever they run; the files stay the single source.
file(GLOB HEAVELAB_SCENARIO_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/*.json)
list(SORT HEAVELAB_SCENARIO_FILES)
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/preset_data.cpp)
add_custom_command(
  OUTPUT ${_gen}
  COMMAND ${CMAKE_COMMAND} -DOUT=${_gen} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/scenarios
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_scenarios.cmake
  DEPENDS ${HEAVELAB_SCENARIO_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_scenarios.cmake
  COMMENT "Embedding preset scenarios" VERBATIM)
# Training exercises (issue 10) and their model answers, embedded the same way.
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
add_library(heavelab_preset_data STATIC ${_gen} ${_genEx} ${_genAns})
set_target_properties(heavelab_preset_data PROPERTIES POSITION_INDEPENDENT_CODE ON)
