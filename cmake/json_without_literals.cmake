# nlohmann-json's json.hpp ends with two user-defined literals,
# operator""_json and operator""_json_pointer. Their bodies call
# json::parse(const char*, const char*), and GCC instantiates all that it
# needs (the whole parser) at the end of every unit that includes the header,
# whether the unit uses the literals or not: with the libraries' precompiled
# header an empty unit took 1.25 s with json.hpp and 0.66 s without the
# literals (median of 8, alternating), and a cold build has about 25 units. grasptune uses neither literal, so
# its code reads the package's header through a copy without them, made here
# in the build folder; everything else of the package (json_fwd.hpp and the
# detail/ headers the copy includes) is read where it is installed.
#
# The copy's folder goes first in the include folders of the package's target
# (nlohmann_json::nlohmann_json), so that every target built with it reads the
# copy. When the header does not have the expected shape, the package's
# header is used as it is.
get_target_property(gt_json_dirs nlohmann_json::nlohmann_json INTERFACE_INCLUDE_DIRECTORIES)
find_file(GT_JSON_HEADER nlohmann/json.hpp PATHS ${gt_json_dirs} NO_DEFAULT_PATH NO_CACHE)
if(GT_JSON_HEADER)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GT_JSON_HEADER})
  file(READ ${GT_JSON_HEADER} gt_json)
  set(gt_literals_begin "inline namespace literals\n{\ninline namespace json_literals\n{\n")
  set(gt_literals_end "}  // namespace json_literals\n}  // namespace literals\n")
  set(gt_global_udls "    using nlohmann::literals::json_literals::operator \"\" _json;")
  string(FIND "${gt_json}" "${gt_literals_begin}" gt_begin)
  string(FIND "${gt_json}" "${gt_literals_end}" gt_end)
  string(FIND "${gt_json}" "${gt_global_udls}" gt_udls)
  # The one block and its using-declarations, each exactly once.
  string(FIND "${gt_json}" "${gt_literals_begin}" gt_begin_last REVERSE)
  if(gt_begin GREATER -1 AND gt_end GREATER gt_begin AND gt_udls GREATER gt_end AND gt_begin EQUAL gt_begin_last)
    string(LENGTH "${gt_literals_end}" gt_end_length)
    math(EXPR gt_after "${gt_end} + ${gt_end_length}")
    string(SUBSTRING "${gt_json}" 0 ${gt_begin} gt_head)
    string(SUBSTRING "${gt_json}" ${gt_after} -1 gt_tail)
    # The global using-declarations of the literals (JSON_USE_GLOBAL_UDLS).
    string(REGEX REPLACE "\n    using nlohmann::literals::json_literals::operator \"\" _json[a-z_]*;[^\n]*" "" gt_tail "${gt_tail}")
    set(gt_copy_dir ${CMAKE_BINARY_DIR}/generated-json)
    set(gt_copy ${gt_copy_dir}/nlohmann/json.hpp)
    file(WRITE ${gt_copy}.new
         "// Made by cmake/json_without_literals.cmake from ${GT_JSON_HEADER}:\n"
         "// that header without its two user-defined literals (operator\"\"_json,\n"
         "// operator\"\"_json_pointer), which grasptune does not use.\n"
         "${gt_head}${gt_tail}")
    # Rewritten only when it changes, so that a reconfigure rebuilds nothing.
    configure_file(${gt_copy}.new ${gt_copy} COPYONLY)
    file(REMOVE ${gt_copy}.new)
    set_target_properties(nlohmann_json::nlohmann_json PROPERTIES
                          INTERFACE_INCLUDE_DIRECTORIES "${gt_copy_dir};${gt_json_dirs}")
    return()
  endif()
endif()
message(STATUS "nlohmann/json.hpp used as installed (its literals were not where expected)")
