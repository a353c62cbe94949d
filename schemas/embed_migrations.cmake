# Writes OUT, a C++ source that holds every schemas/migrations/NNN_*.sql file
# as a string, in order; the catalogue applies them on open.
file(GLOB files "${DIR}/[0-9][0-9][0-9]_*.sql")
list(SORT files)
set(body "")
foreach(f ${files})
  file(READ "${f}" sql)
  get_filename_component(name "${f}" NAME)
  string(APPEND body "  {\"${name}\", R\"dampsel_sql(${sql})dampsel_sql\"},\n")
endforeach()
file(WRITE "${OUT}.tmp" "// Generated from schemas/migrations by schemas/embed_migrations.cmake. Do not edit.\n#include \"catalogue/migrations.h\"\nnamespace dampsel::catalogue {\nconst std::vector<Migration>& Migrations() {\n  static const std::vector<Migration> m = {\n${body}  };\n  return m;\n}\n}  // namespace dampsel::catalogue\n")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
