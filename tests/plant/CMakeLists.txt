twip_add_test(plant_tests LABEL unit
  SOURCES plant_energy_test.cpp plant_ramp_test.cpp plant_linearisation_test.cpp
          plant_corner_test.cpp terrain_test.cpp paper_model_test.cpp plant_motor_test.cpp
          plant_kinematics_test.cpp plant_yaw_test.cpp
  LIBS twip_sim)
