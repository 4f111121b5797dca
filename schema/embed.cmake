# Writes OUT, a C++ file defining pairlab::schema::migrations() from the FILES given.
set(body "#include \"schema/migrations.h\"\n\nnamespace pairlab::schema {\n\nconst std::vector<Migration>& migrations() {\n  static const std::vector<Migration> all = {\n")
string(REPLACE "|" ";" files "${FILES}")
foreach(file IN LISTS files)
  get_filename_component(name ${file} NAME_WE)
  string(SUBSTRING ${name} 0 4 number)
  math(EXPR version "${number}")
  file(READ ${file} sql)
  # A raw string literal keeps the SQL byte for byte; the delimiter cannot occur in SQL we write.
  string(APPEND body "      {${version}, \"${name}\", R\"pairlab_sql(${sql})pairlab_sql\"},\n")
endforeach()
string(APPEND body "  };\n  return all;\n}\n\n}  // namespace pairlab::schema\n")
file(WRITE ${OUT} "${body}")
