# Core numerical library: model, control, sim, report. No SQLite, CLI11 or NLopt here.
add_library(dampsel_core
  model/quarter_car.cpp
  control/slicot.cpp
  control/state_space.cpp
  control/rational.cpp
  control/h2_synthesis.cpp
  control/impedance.cpp
  sim/discretize.cpp
  sim/closed_loop.cpp
  damper/curve.cpp
  ride/iso2631.cpp
  ride/metrics.cpp
  ride/measured.cpp
  ride/stochastic.cpp
  road/road.cpp
  rig/record.cpp
  sim/ride_simulation.cpp
  report/json.cpp
  report/paper.cpp
)
target_include_directories(dampsel_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(dampsel_core PUBLIC cxx_std_20)
target_link_libraries(dampsel_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE ${SLICOT_LIBRARY} ${LAPACKE_LIBRARY} ${LAPACK_LIBRARIES} gfortran)
target_include_directories(dampsel_core PRIVATE ${LAPACKE_INCLUDE_DIR})

# Damper curves and the catalogue. Only catalogue/ includes sqlite3.h.
set(MIGRATIONS_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/migrations.cpp)
file(GLOB MIGRATION_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/schemas/migrations/*.sql)
add_custom_command(
  OUTPUT ${MIGRATIONS_CPP}
  COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/schemas/migrations -DOUT=${MIGRATIONS_CPP}
          -P ${PROJECT_SOURCE_DIR}/schemas/embed_migrations.cmake
  DEPENDS ${MIGRATION_FILES} ${PROJECT_SOURCE_DIR}/schemas/embed_migrations.cmake
  COMMENT "Embedding schema migrations")
add_library(dampsel_catalogue
  damper/adjustable.cpp
  damper/dyno.cpp
  damper/fit.cpp
  catalogue/curve_file.cpp
  catalogue/exchange.cpp
  catalogue/dyno_file.cpp
  catalogue/database.cpp
  catalogue/catalogue.cpp
  catalogue/build.cpp
  catalogue/rig_store.cpp
  ${MIGRATIONS_CPP}
)
target_include_directories(dampsel_catalogue PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(dampsel_catalogue PUBLIC cxx_std_20)
target_link_libraries(dampsel_catalogue
  PUBLIC dampsel_core Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE SQLite::SQLite3 OpenSSL::Crypto Ceres::ceres)

# Verification: a candidate emulated by the impedance-controlled test vehicle.
add_library(dampsel_verify verify/emulation.cpp)
target_link_libraries(dampsel_verify PUBLIC dampsel_core)

# Ranking: the only code that uses NLopt.
add_library(dampsel_rank rank/rank.cpp rank/screening.cpp rank/minimize.cpp rank/ideal.cpp)
target_link_libraries(dampsel_rank PUBLIC dampsel_core dampsel_catalogue dampsel_verify PRIVATE NLopt::nlopt Threads::Threads)

# Rig records fitted with Ceres and matched to the catalogue.
add_library(dampsel_rig rig/fit.cpp rig/match.cpp)
target_link_libraries(dampsel_rig PUBLIC dampsel_core dampsel_catalogue dampsel_rank PRIVATE Ceres::ceres)

# Reports: HTML pages with inline SVG plots, at the end of the flow.
add_library(dampsel_report report/svg.cpp report/html.cpp report/rank_report.cpp report/damper_report.cpp report/rank_json.cpp report/rig_json.cpp
                           report/emulation_report.cpp report/fit_report.cpp report/ride_report.cpp report/match_report.cpp)
target_link_libraries(dampsel_report PUBLIC dampsel_core dampsel_rank dampsel_rig dampsel_verify nlohmann_json::nlohmann_json)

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
target_link_libraries(dampsel_cli PUBLIC dampsel_core dampsel_catalogue dampsel_verify dampsel_rank dampsel_rig dampsel_report CLI11::CLI11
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
