# Writes a C++ file holding every schema/sql/NNN_*.sql as a string (so the server needs no files at
# run time). Called at configure time from server/CMakeLists.txt; an optional third argument names the
# function (default embedded_migrations, the SQLite ones) and a fourth its header.
function(vp_embed_migrations sql_dir output)
  set(function_name embedded_migrations)
  set(header store/migrations.h)
  if(ARGC GREATER 2)
    set(function_name ${ARGV2})
    set(header ${ARGV3})
  endif()
  file(GLOB sql_files ${sql_dir}/[0-9][0-9][0-9]_*.sql)
  list(SORT sql_files)
  set(entries "")
  foreach(file ${sql_files})
    get_filename_component(name ${file} NAME)
    string(SUBSTRING ${name} 0 3 number)
    math(EXPR version "${number}")
    file(READ ${file} sql)
    string(APPEND entries "    {${version}, \"${name}\", R\"vpsql(${sql})vpsql\"},\n")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  endforeach()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${sql_dir})
  file(WRITE ${output}.tmp "// Generated from ${sql_dir} by server/store/embed_migrations.cmake.\n"
    "#include \"${header}\"\n\nnamespace vp::server {\n\n"
    "std::span<const Migration> ${function_name}() {\n"
    "  static const Migration migrations[] = {\n${entries}  };\n"
    "  return migrations;\n}\n\n}  // namespace vp::server\n")
  file(COPY_FILE ${output}.tmp ${output} ONLY_IF_DIFFERENT)
endfunction()
