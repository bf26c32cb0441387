# The engine: plain C++20 over Eigen and ODE, no Qt (the robot link's transports aside,
# in a target of their own under link/). One target per folder.
foreach(area common robot sim gait evo evaluation safety ident render link mpi)
    add_subdirectory(${area})
endforeach()
