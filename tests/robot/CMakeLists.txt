gs_add_test(test_robot SOURCES test_robot.cpp LIBS gs_robot)
