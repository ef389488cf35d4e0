find_package(OpenCV 4 REQUIRED COMPONENTS core calib3d)

hil_add_module(sensors
  SOURCES
    camera.cpp
    encoders.cpp
    geodesy.cpp
    gnss.cpp
    imu.cpp
    laser.cpp
    sensor_suite.cpp
  PUBLIC_DEPS hil::plant
  PRIVATE_DEPS opencv_core opencv_calib3d)
# OpenCV's headers flood C++20 builds with deprecated-enum warnings: include them as system headers.
target_include_directories(hil_sensors SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
