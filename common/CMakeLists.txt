hil_add_module(common
  SOURCES random.cpp
  PUBLIC_DEPS Eigen3::Eigen)
