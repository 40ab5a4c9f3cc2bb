# Writes a C++ file holding every schema/sql/NNN_*.sql as a string (so the server needs no files at
# run time). Called at configure time from server/CMakeLists.txt.
function(vp_embed_migrations sql_dir output)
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
  file(WRITE ${output}.tmp "// Generated from schema/sql by server/store/embed_migrations.cmake.\n"
    "#include \"store/migrations.h\"\n\nnamespace vp::server {\n\n"
    "std::span<const Migration> embedded_migrations() {\n"
    "  static const Migration migrations[] = {\n${entries}  };\n"
    "  return migrations;\n}\n\n}  // namespace vp::server\n")
  file(COPY_FILE ${output}.tmp ${output} ONLY_IF_DIFFERENT)
endfunction()
