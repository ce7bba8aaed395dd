find_package(benchmark REQUIRED)
find_package(mujoco REQUIRED)

add_executable(gantry_bench loads_bench.cpp)
target_link_libraries(gantry_bench PRIVATE gantry::loads benchmark::benchmark mujoco::mujoco)
target_compile_options(gantry_bench PRIVATE ${GANTRY_WARNINGS})
