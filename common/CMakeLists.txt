# The foundation: time, poses, units, seeded randomness, errors, and the configuration archives
# (described structs, their one YAML reader, their key tables). yaml-cpp stays private: no
# header of common includes it.
find_package(yaml-cpp REQUIRED)

hil_add_module(common
  SOURCES config_doc.cpp random.cpp yaml_archive.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS yaml-cpp)
