# process: how the tools behave as processes: SIGINT and SIGTERM taken as requests to stop
# cleanly (interrupt_watch), and a batch's child stopping with its batch (parent_watch). Linked
# by the solver, jointgen and batch; depends on nothing of the project.
add_library(process src/interrupt_watch.cpp src/parent_watch.cpp)
target_include_directories(process PUBLIC include)
target_compile_features(process PUBLIC cxx_std_20)
