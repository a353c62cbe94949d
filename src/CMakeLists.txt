# One library per folder, linked as the flow runs (guides/architecture.md):
#
#   common ← lti ← model ← control ← sim ← ride ← verify ← rank ← report ← cli
#   road, damper ← catalogue ← rig;  optimize (NLopt) under rank and rig
#
# dampsel_layer(FOLDER [DEPS folder…] [LINK target…] [SOURCES extra…])
# builds dampsel_FOLDER from FOLDER/*.cpp and links the DEPS' libraries
# publicly. At configure time it checks every #include "dir/…" of the
# folder's files against the DEPS and their own: a folder that reaches back
# up the flow is a configure error, not a review comment.
function(dampsel_layer folder)
  cmake_parse_arguments(L "" "" "DEPS;LINK;SOURCES" ${ARGN})
  set(allowed ${folder} common)
  foreach(dep IN LISTS L_DEPS)
    get_property(dep_allowed GLOBAL PROPERTY DAMPSEL_LAYER_${dep})
    if(NOT dep_allowed)
      message(FATAL_ERROR "dampsel_layer(${folder}): ${dep} is not defined yet")
    endif()
    list(APPEND allowed ${dep_allowed})
  endforeach()
  list(REMOVE_DUPLICATES allowed)
  set_property(GLOBAL PROPERTY DAMPSEL_LAYER_${folder} ${allowed})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.h)
  foreach(file IN LISTS sources headers)
    file(STRINGS ${file} includes REGEX "^#include \"[a-z_]+/")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^#include \"([a-z_]+)/.*" "\\1" dir "${line}")
      if(NOT dir IN_LIST allowed)
        file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${file})
        message(FATAL_ERROR "${rel}: includes ${dir}/, which ${folder}/ may not use (it may use: ${allowed}); "
                            "see the layering in src/CMakeLists.txt")
      endif()
    endforeach()
  endforeach()
  set(deps)
  foreach(dep IN LISTS L_DEPS)
    list(APPEND deps dampsel_${dep})
  endforeach()
  add_library(dampsel_${folder} ${sources} ${L_SOURCES})
  target_link_libraries(dampsel_${folder} PUBLIC dampsel_common ${deps} PRIVATE ${L_LINK})
endfunction()

# Header-only base: numerics, text, ids, the thread pool.
add_library(dampsel_common INTERFACE)
target_include_directories(dampsel_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(dampsel_common INTERFACE cxx_std_20)
target_link_libraries(dampsel_common INTERFACE Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
set_property(GLOBAL PROPERTY DAMPSEL_LAYER_common common)

# LTI systems and the only calls into SLICOT and LAPACK.
dampsel_layer(lti LINK ${SLICOT_LIBRARY} ${LAPACKE_LIBRARY} ${LAPACK_LIBRARIES} gfortran)
target_include_directories(dampsel_lti PRIVATE ${LAPACKE_INCLUDE_DIR})
dampsel_layer(model DEPS lti)
dampsel_layer(control DEPS model lti)
dampsel_layer(road)
dampsel_layer(damper LINK Ceres::ceres)
dampsel_layer(sim DEPS control damper model road)
dampsel_layer(ride DEPS sim control road)
# Verification: a candidate emulated by the impedance-controlled test vehicle.
dampsel_layer(verify DEPS ride sim model)
# The only code that uses NLopt, under the ranking and the rig match.
dampsel_layer(optimize DEPS damper LINK NLopt::nlopt)

# The catalogue: the only code that includes sqlite3.h.
set(MIGRATIONS_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/migrations.cpp)
file(GLOB MIGRATION_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/schemas/migrations/*.sql)
add_custom_command(
  OUTPUT ${MIGRATIONS_CPP}
  COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/schemas/migrations -DOUT=${MIGRATIONS_CPP}
          -P ${PROJECT_SOURCE_DIR}/schemas/embed_migrations.cmake
  DEPENDS ${MIGRATION_FILES} ${PROJECT_SOURCE_DIR}/schemas/embed_migrations.cmake
  COMMENT "Embedding schema migrations")
dampsel_layer(catalogue DEPS damper SOURCES ${MIGRATIONS_CPP} LINK SQLite::SQLite3 OpenSSL::Crypto)

# Ranking: screening, the ideal damper, the time-domain check and verification.
dampsel_layer(rank DEPS ride verify optimize damper)
# Rig records, their store, the Ceres impedance fit and the catalogue match.
dampsel_layer(rig DEPS catalogue sim optimize LINK Ceres::ceres)
# Reports: JSON, HTML pages with inline SVG plots, at the end of the flow.
dampsel_layer(report DEPS rank rig verify)

# The command layer is a library so that tests can call Run(options) without argv.
add_library(dampsel_cli
  cli/app.cpp
  cli/catalogue_access.cpp
  cli/comfort.cpp
  cli/common.cpp
  cli/db.cpp
  cli/import.cpp
  cli/list.cpp
  cli/rank.cpp
  cli/report.cpp
  cli/rig.cpp
  cli/runs.cpp
  cli/ride.cpp
  cli/show.cpp
  cli/vehicle_options.cpp
  cli/vehicles.cpp
  cli/design.cpp
  cli/emulate.cpp
  cli/export.cpp
  cli/simulate.cpp
  cli/paper.cpp
)
target_link_libraries(dampsel_cli PUBLIC dampsel_catalogue dampsel_rank dampsel_rig dampsel_report CLI11::CLI11
                                  PRIVATE Ceres::ceres)  # glog, through Ceres, for SetSolverLogging
set(DAMPSEL_SHIPPED_CATALOGUE ${PROJECT_BINARY_DIR}/db/dampsel.sqlite)
target_compile_definitions(dampsel_cli PUBLIC DAMPSEL_VERSION="${PROJECT_VERSION}"
                                       PRIVATE DAMPSEL_SHIPPED_CATALOGUE="${DAMPSEL_SHIPPED_CATALOGUE}"
                                               DAMPSEL_VEHICLES_DIR="${PROJECT_SOURCE_DIR}/db/vehicles")

add_executable(dampsel cli/main.cpp)
target_link_libraries(dampsel PRIVATE dampsel_cli)

# The shipped catalogue, rebuilt from db/ whenever its data, its manifest or
# dampsel change. SOURCE_DATE_EPOCH pins the import times (reproducible).
file(GLOB_RECURSE CATALOGUE_DATA CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/db/data/*)
add_custom_command(
  OUTPUT ${DAMPSEL_SHIPPED_CATALOGUE}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/db
  COMMAND ${CMAKE_COMMAND} -E env SOURCE_DATE_EPOCH=1765670400
          $<TARGET_FILE:dampsel> db build --manifest ${PROJECT_SOURCE_DIR}/db/catalogue.json --out ${DAMPSEL_SHIPPED_CATALOGUE}
  DEPENDS dampsel ${PROJECT_SOURCE_DIR}/db/catalogue.json ${CATALOGUE_DATA}
  COMMENT "Building the shipped damper catalogue from db/")
add_custom_target(catalogue ALL DEPENDS ${DAMPSEL_SHIPPED_CATALOGUE})
