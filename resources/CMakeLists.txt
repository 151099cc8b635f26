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
add_library(heavelab_preset_data STATIC ${_gen})
set_target_properties(heavelab_preset_data PROPERTIES POSITION_INDEPENDENT_CODE ON)
