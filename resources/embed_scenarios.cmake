# Writes OUT: a C++ file defining heavelab::detail::FUNC() (default presetFiles) with the text of
# each DIR/*.EXT (default json), in the order of ORDER (comma-separated ids: DIR/<id>.json) when
# given, else in file-name order.
if(NOT DEFINED FUNC)
  set(FUNC presetFiles)
endif()
if(NOT DEFINED EXT)
  set(EXT json)
endif()
set(_body "")
if(DEFINED ORDER)
  string(REPLACE "," ";" _ids "${ORDER}")
  set(FILES "")
  foreach(_id IN LISTS _ids)
    list(APPEND FILES ${DIR}/${_id}.json)
  endforeach()
else()
  file(GLOB FILES ${DIR}/*.${EXT})
  list(SORT FILES)
endif()
foreach(f IN LISTS FILES)
  file(READ ${f} _txt)
  get_filename_component(_name ${f} NAME)
  string(APPEND _body "    {\"${_name}\", R\"hljson(${_txt})hljson\"},\n")
endforeach()
file(WRITE ${OUT} "// Generated from ${DIR}/*.${EXT} by embed_scenarios.cmake. Do not edit.
#include <string_view>
#include <utility>
#include <vector>
namespace heavelab::detail {
const std::vector<std::pair<std::string_view, std::string_view>>& ${FUNC}() {
  static const std::vector<std::pair<std::string_view, std::string_view>> files{
${_body}  };
  return files;
}
}  // namespace heavelab::detail
")
