# The bench: scenarios, the closed loop of plant, sensors and firmware, checks and reports.
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
find_package(PNG REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(ZLIB REQUIRED)  # MCAP: crc32
find_library(ZSTD_LIBRARY zstd REQUIRED)  # MCAP: chunk compression (libzstd-dev)

# Each check is one checks/<name>_check.cpp (and its header), listed in checks/check_list.hpp.
file(GLOB CHECK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/checks/*_check.cpp)

hil_add_module(bench
  SOURCES
    actuation.cpp
    campaign_db.cpp
    campaign_page.cpp
    campaign_report.cpp
    campaign_runner.cpp
    catalogue_spec.cpp
    checks/check.cpp
    checks/collected_route.cpp
    ${CHECK_SOURCES}
    closed_loop.cpp
    realtime_pacer.cpp
    recheck.cpp
    firmware_attachment.cpp
    firmware_process.cpp
    mcap_writer.cpp
    outcome.cpp
    nmea.cpp
    nmea_output.cpp
    reference_estimator.cpp
    reference_route.cpp
    report.cpp
    run.cpp
    run_recording.cpp
    run_report.cpp
    scenario.cpp
    sensor_frames.cpp
    taps/end_conditions.cpp
    taps/frame_log_tap.cpp
    taps/progress_tap.cpp
    taps/signal_tap.cpp
    taps/trajectory_tap.cpp
    trajectory_picture.cpp
    truth_log.cpp
    verdict.cpp
  PUBLIC_DEPS hil::sensors hil::firmware_iface hil::fault_injection
  PRIVATE_DEPS hil::firmware_link yaml-cpp SQLite::SQLite3 nlohmann_json::nlohmann_json opencv_core opencv_imgproc PNG::PNG ZLIB::ZLIB ${ZSTD_LIBRARY})
target_compile_definitions(hil_bench PUBLIC HIL_BENCH_VERSION="${PROJECT_VERSION}")  # bench/version.hpp
target_include_directories(hil_bench SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
