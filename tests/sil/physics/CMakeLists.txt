# The physics and the simulated devices on their own, against expected values from first principles.
leash_add_test(test_sim_physics LABEL sil
  SOURCES test_robot_body.cpp test_contacts.cpp test_sim_wheel_motors.cpp test_sim_ultrasonic.cpp
          test_sim_compass.cpp test_sim_pan_servo.cpp test_sim_gripper.cpp test_determinism.cpp
          test_physics_speed.cpp
  LIBRARIES leash_sim_devices)
