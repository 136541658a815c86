# bicopter_learn: TSK models learned from (input, command) data by ANFIS's hybrid rule (least
# squares for the consequents, Levenberg–Marquardt for the premises, both from bicopter::fit),
# and the closed-loop refinement of a learned model on a tuning spec's cost (bicopter::tune).
add_library(bicopter_learn STATIC src/partition.cpp src/hybrid.cpp src/model.cpp src/closed_loop.cpp)
add_library(bicopter::learn ALIAS bicopter_learn)
target_include_directories(bicopter_learn PUBLIC include)
target_link_libraries(bicopter_learn PUBLIC bicopter::fit bicopter::interop bicopter::tune tsk::tsk
                                     PRIVATE project_warnings)
