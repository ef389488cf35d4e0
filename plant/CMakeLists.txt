hil_add_module(plant
  SOURCES
    arena.cpp
    ball.cpp
    ball_flight.cpp
    chassis.cpp
    collector.cpp
    events.cpp
    motor.cpp
    plant.cpp
    plant_def.cpp
    serve.cpp
    storage.cpp
    truth.cpp
  PUBLIC_DEPS hil::common
  PRIVATE_DEPS box2d::box2d)
