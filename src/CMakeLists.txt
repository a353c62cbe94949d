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
  report/json.cpp
  report/paper.cpp
)
target_include_directories(dampsel_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(dampsel_core PUBLIC cxx_std_20)
target_link_libraries(dampsel_core
  PUBLIC Eigen3::Eigen
  PRIVATE ${SLICOT_LIBRARY} ${LAPACKE_LIBRARY} ${LAPACK_LIBRARIES} gfortran)
target_include_directories(dampsel_core PRIVATE ${LAPACKE_INCLUDE_DIR})

# The command layer is a library so that tests can call Run(options) without argv.
add_library(dampsel_cli
  cli/app.cpp
  cli/common.cpp
  cli/vehicle_options.cpp
  cli/design.cpp
  cli/simulate.cpp
  cli/paper.cpp
)
target_link_libraries(dampsel_cli PUBLIC dampsel_core CLI11::CLI11)
target_compile_definitions(dampsel_cli PUBLIC DAMPSEL_VERSION="${PROJECT_VERSION}")

add_executable(dampsel cli/main.cpp)
target_link_libraries(dampsel PRIVATE dampsel_cli)
