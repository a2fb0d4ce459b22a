cmake_minimum_required(VERSION 3.16)
project(coder LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

set(CODER_ROS_DEPS
  roscpp roslib rosbag std_msgs std_srvs sensor_msgs geometry_msgs visualization_msgs
  tf2 tf2_ros cv_bridge image_transport)
find_package(catkin REQUIRED COMPONENTS ${CODER_ROS_DEPS} message_generation)
find_package(Torch REQUIRED)
find_package(mujoco REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(urdfdom REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

add_message_files(FILES
  Action.msg ArmState.msg Transition.msg PackedBatch.msg ReplayStats.msg
  PolicyWeights.msg TrainingStats.msg EpisodeResult.msg TeleopCommand.msg)
add_service_files(FILES
  Step.srv Reset.srv Stop.srv ClearError.srv Expert.srv Insert.srv Sample.srv Stats.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs sensor_msgs)

catkin_package(CATKIN_DEPENDS message_runtime ${CODER_ROS_DEPS})


# ---------------------------------------------------------------------------
# ROS-free libraries. They see only include/ and their own dependencies: no
# catkin include directories and no generated message headers, so a ROS
# include there fails to build where catkin's headers live outside /usr, and
# the ros_free_sources test rejects it everywhere.
set(CODER_INCLUDE ${PROJECT_SOURCE_DIR}/include)

find_package(Threads REQUIRED)

add_library(coder_core
  src/core/action.cpp
  src/core/atomic_file.cpp
  src/core/best_policy.cpp
  src/core/coder_config.cpp
  src/core/command_line.cpp
  src/core/critic_watch.cpp
  src/core/csv_log.cpp
  src/core/env.cpp
  src/core/episode_runner.cpp
  src/core/memory_tuning.cpp
  src/core/metrics.cpp
  src/core/random_state.cpp
  src/core/training_loop.cpp
  src/core/transition.cpp
  src/core/update_schedule.cpp
  src/core/yaml_reader.cpp)
target_include_directories(coder_core PUBLIC ${CODER_INCLUDE})
target_link_libraries(coder_core PUBLIC yaml-cpp)

add_library(coder_learning
  src/learning/image_crop.cpp
  src/learning/networks.cpp
  src/learning/policy.cpp
  src/learning/policy_archive.cpp
  src/learning/sac_agent.cpp
  src/learning/torch_runtime.cpp)
target_link_libraries(coder_learning PUBLIC coder_core PRIVATE ${TORCH_LIBRARIES})

add_library(coder_replay
  src/replay/crc32c.cpp
  src/replay/replay_buffer.cpp
  src/replay/segment_log.cpp)
target_link_libraries(coder_replay PUBLIC coder_core)

# The simulator's headless GL: EGL surfaceless on Mesa, or OSMesa where Mesa's
# EGL is missing. A binary links one of them, never both.
set(CODER_GL_BACKEND "EGL" CACHE STRING "headless GL of the simulator's cameras: EGL or OSMesa")
set_property(CACHE CODER_GL_BACKEND PROPERTY STRINGS EGL OSMesa)
find_library(OSMESA_LIBRARY OSMesa)
add_library(coder_sim_objects OBJECT
  src/sim/mujoco_model.cpp
  src/sim/renderer.cpp
  src/sim/sim_config.cpp
  src/sim/tasks.cpp
  src/sim/urdf_mjcf.cpp
  src/sim/xarm_sim.cpp)
set_target_properties(coder_sim_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(coder_sim_objects PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(coder_sim_objects PUBLIC coder_core mujoco::mujoco)
# coder_sim_<backend>: the simulator on one GL backend.
function(coder_sim_library name backend)
  if(backend STREQUAL "EGL")
    add_library(${name} $<TARGET_OBJECTS:coder_sim_objects> src/sim/gl_context_egl.cpp)
    target_link_libraries(${name} PRIVATE OpenGL::EGL OpenGL::OpenGL)
  elseif(backend STREQUAL "OSMesa")
    if(NOT OSMESA_LIBRARY)
      message(FATAL_ERROR "CODER_GL_BACKEND=OSMesa needs libOSMesa (Debian: libosmesa6-dev)")
    endif()
    add_library(${name} $<TARGET_OBJECTS:coder_sim_objects> src/sim/gl_context_osmesa.cpp)
    target_link_libraries(${name} PRIVATE ${OSMESA_LIBRARY})
  else()
    message(FATAL_ERROR "CODER_GL_BACKEND: '${backend}' is not one of EGL, OSMesa")
  endif()
  target_link_libraries(${name} PUBLIC coder_core mujoco::mujoco PRIVATE ${urdfdom_LIBRARIES})
endfunction()
coder_sim_library(coder_sim ${CODER_GL_BACKEND})

add_library(coder_xarm
  src/xarm/arm_driver.cpp
  src/xarm/client.cpp
  src/xarm/commands.cpp
  src/xarm/controller_error.cpp
  src/xarm/driver_config.cpp
  src/xarm/fake_controller.cpp
  src/xarm/frame_codec.cpp
  src/xarm/gripper_modbus.cpp
  src/xarm/realtime_report.cpp
  src/xarm/report_stream.cpp
  src/xarm/socket.cpp)
target_link_libraries(coder_xarm PUBLIC coder_core Threads::Threads)

add_library(coder_camera
  src/camera/camera_config.cpp
  src/camera/frame_source.cpp)
target_include_directories(coder_camera SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(coder_camera PUBLIC coder_core PRIVATE ${OpenCV_LIBS})

add_library(coder_teleop
  src/teleop/joystick_device.cpp
  src/teleop/joystick_state.cpp
  src/teleop/teleop.cpp
  src/teleop/teleop_mapping.cpp)
target_link_libraries(coder_teleop PUBLIC coder_core)

# ---------------------------------------------------------------------------
# Tools: benchmarks and small command-line programs.
add_executable(coder_policy_act src/tools/policy_act.cpp)
target_link_libraries(coder_policy_act coder_learning)
add_executable(coder_sim_view src/tools/sim_view.cpp)
target_link_libraries(coder_sim_view coder_sim coder_learning opencv_core opencv_imgproc
  opencv_imgcodecs opencv_videoio)
target_compile_definitions(coder_sim_view PRIVATE CODER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(coder_trace_contacts src/tools/trace_contacts.cpp)
target_link_libraries(coder_trace_contacts coder_sim)
target_compile_definitions(coder_trace_contacts PRIVATE CODER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(coder_experiment src/tools/experiment.cpp)
target_link_libraries(coder_experiment coder_learning coder_replay coder_sim)
target_compile_definitions(coder_experiment PRIVATE CODER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(coder_bench_replay src/tools/bench_replay.cpp)
target_link_libraries(coder_bench_replay coder_replay)
add_executable(coder_bench_sim src/tools/bench_sim.cpp)
target_link_libraries(coder_bench_sim coder_sim)
target_compile_definitions(coder_bench_sim PRIVATE CODER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(coder_bench_learner src/tools/bench_learner.cpp)
target_link_libraries(coder_bench_learner coder_learning)

# ---------------------------------------------------------------------------
# The only library that includes ROS headers: message <-> core conversions.
add_library(coder_ros
  src/ros/conversions.cpp
  src/ros/demo_bag.cpp
  src/ros/replay_conversions.cpp
  src/ros/actor_server.cpp
  src/ros/learner_server.cpp
  src/ros/replay_server.cpp
  src/ros/ros_arm_env.cpp
  src/ros/ros_replay_store.cpp
  src/ros/sim_arm_server.cpp
  src/ros/xarm_driver_server.cpp
  src/ros/camera_server.cpp
  src/ros/teleop_server.cpp)
target_include_directories(coder_ros PUBLIC ${catkin_INCLUDE_DIRS} ${CATKIN_DEVEL_PREFIX}/include)
target_link_libraries(coder_ros PUBLIC
  coder_core coder_learning coder_replay coder_sim coder_xarm coder_camera coder_teleop ${catkin_LIBRARIES})
add_dependencies(coder_ros ${PROJECT_NAME}_generate_messages_cpp)

# ---------------------------------------------------------------------------
# ROS nodes and ROS tools: thin mains over coder_ros.
add_executable(replay_buffer src/nodes/replay_buffer_node.cpp)
target_link_libraries(replay_buffer coder_ros)
add_executable(xarm_sim src/nodes/xarm_sim_node.cpp)
target_link_libraries(xarm_sim coder_ros)
add_executable(teleop src/nodes/teleop_node.cpp)
target_link_libraries(teleop coder_ros)
add_executable(camera src/nodes/camera_node.cpp)
target_link_libraries(camera coder_ros)
add_executable(xarm_driver src/nodes/xarm_driver_node.cpp)
target_link_libraries(xarm_driver coder_ros)
add_executable(actor src/nodes/actor_node.cpp)
target_link_libraries(actor coder_ros)
add_executable(learner src/nodes/learner_node.cpp)
target_link_libraries(learner coder_ros)
add_executable(coder_demo_bag src/nodes/demo_bag_tool.cpp)
target_link_libraries(coder_demo_bag coder_ros)

# ---------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)

  function(coder_gtest name)
    catkin_add_gtest(${name} ${ARGN} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE CODER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_libraries(${name} gtest_main)
  endfunction()

  coder_gtest(test_core test/core/test_action.cpp test/core/test_command_line.cpp
    test/core/test_yaml_reader.cpp
    test/core/test_coder_config.cpp test/core/test_training_loop.cpp test/core/test_csv_log.cpp
    test/core/test_critic_watch.cpp test/core/test_best_policy.cpp
    test/core/test_random_state.cpp)
  target_link_libraries(test_core coder_core)

  coder_gtest(test_learning test/learning/test_torch_runtime.cpp
    test/learning/test_image_crop.cpp test/learning/test_sac_agent.cpp)
  target_link_libraries(test_learning coder_learning ${TORCH_LIBRARIES})
  target_compile_definitions(test_learning PRIVATE
    CODER_POLICY_TOOL="$<TARGET_FILE:coder_policy_act>")
  add_dependencies(test_learning coder_policy_act)

  coder_gtest(test_replay test/replay/test_crc32c.cpp test/replay/test_replay_buffer.cpp)
  target_link_libraries(test_replay coder_replay)

  coder_gtest(test_sim test/sim/test_mujoco_model.cpp test/sim/test_xarm_sim.cpp
    test/sim/test_urdf_mjcf.cpp test/sim/test_rendering.cpp)
  target_include_directories(test_sim PRIVATE ${urdfdom_INCLUDE_DIRS})
  target_link_libraries(test_sim coder_sim ${urdfdom_LIBRARIES} Eigen3::Eigen)
  # The rendering tests again on the other backend (OSMesa when the build uses EGL).
  if(OSMESA_LIBRARY AND CODER_GL_BACKEND STREQUAL "EGL")
    coder_sim_library(coder_sim_osmesa OSMesa)
    coder_gtest(test_rendering_osmesa test/sim/test_rendering.cpp)
    target_link_libraries(test_rendering_osmesa coder_sim_osmesa)
  endif()

  coder_gtest(test_xarm test/xarm/test_frame_codec.cpp test/xarm/test_commands.cpp
    test/xarm/test_arm_driver.cpp)
  target_link_libraries(test_xarm coder_xarm)

  coder_gtest(test_camera test/camera/test_frame_source.cpp)
  target_include_directories(test_camera SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(test_camera coder_camera ${OpenCV_LIBS})

  coder_gtest(test_teleop test/teleop/test_joystick_state.cpp test/teleop/test_teleop.cpp)
  target_link_libraries(test_teleop coder_teleop)
  target_compile_definitions(test_teleop PRIVATE CODER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  coder_gtest(test_ros_messages test/ros/test_messages.cpp test/ros/test_demo_bag.cpp
              test/ros/test_actor_policy.cpp)
  target_link_libraries(test_ros_messages coder_ros)

  add_rostest_gtest(test_robot_description test/rostest/robot_description.test
    test/rostest/test_robot_description.cpp)
  target_link_libraries(test_robot_description coder_ros Eigen3::Eigen)

  add_test(NAME experiment_smoke
    COMMAND ${PROJECT_SOURCE_DIR}/test/test_experiment.sh $<TARGET_FILE:coder_experiment>
      ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/experiment_smoke)

  add_rostest_gtest(test_replay_buffer_node test/rostest/replay_buffer.test
    test/rostest/test_replay_buffer_node.cpp)
  target_link_libraries(test_replay_buffer_node coder_ros)

  add_rostest_gtest(test_xarm_sim_node test/rostest/xarm_sim.test
    test/rostest/test_xarm_sim_node.cpp)
  target_link_libraries(test_xarm_sim_node coder_ros)
  add_rostest_gtest(test_camera_node test/rostest/camera.test test/rostest/test_camera_node.cpp)
  target_include_directories(test_camera_node SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(test_camera_node coder_ros ${OpenCV_LIBS})
  add_dependencies(test_camera_node camera)
  add_rostest_gtest(test_train_faults test/rostest/train_faults.test test/rostest/test_train_faults.cpp)
  target_link_libraries(test_train_faults coder_ros)
  add_dependencies(test_train_faults replay_buffer xarm_sim actor learner)
  add_rostest_gtest(test_teleop_node test/rostest/teleop.test test/rostest/test_teleop_node.cpp)
  target_link_libraries(test_teleop_node coder_ros)
  add_dependencies(test_teleop_node teleop xarm_sim)
  add_rostest_gtest(test_teleop_demos test/rostest/teleop_demos.test test/rostest/test_teleop_demos.cpp)
  target_link_libraries(test_teleop_demos coder_ros)
  add_dependencies(test_teleop_demos teleop xarm_sim actor replay_buffer)
  add_rostest_gtest(test_xarm_driver_node test/rostest/xarm_driver.test
    test/rostest/test_xarm_driver_node.cpp)
  target_link_libraries(test_xarm_driver_node coder_ros)
  add_dependencies(test_xarm_driver_node xarm_driver)

  add_rostest_gtest(test_actor_params test/rostest/actor_params.test
    test/rostest/test_actor_params.cpp)
  target_link_libraries(test_actor_params ${catkin_LIBRARIES})
  add_dependencies(test_actor_params actor)

  add_rostest_gtest(test_train_graph test/rostest/train_graph.test
    test/rostest/test_train_graph.cpp)
  target_link_libraries(test_train_graph coder_ros)
  add_dependencies(test_train_graph replay_buffer xarm_sim actor learner)

  # Source checks that run with every test command.
  add_test(NAME ros_free_sources
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_ros_free.sh ${PROJECT_SOURCE_DIR})
  add_test(NAME script_options
    COMMAND ${PROJECT_SOURCE_DIR}/test/test_scripts.sh ${PROJECT_SOURCE_DIR})
  find_program(CLANG_FORMAT_PROGRAM clang-format)
  if(CLANG_FORMAT_PROGRAM)
    add_test(NAME clang_format
      COMMAND ${PROJECT_SOURCE_DIR}/scripts/lint.sh --format-only
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endif()
endif()

# ---------------------------------------------------------------------------
# Install space. `roslaunch coder <file>` searches the package's source
# directory recursively, following symlinks, and catkin_ws/src/coder links back
# to the repository root: from the devel space that search never ends cleanly.
# The install space has no such loop, so the launch files are used from there
# (make train sources catkin_ws/install/setup.bash).
install(TARGETS coder_core coder_learning coder_replay coder_sim coder_xarm coder_camera coder_teleop coder_ros
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS replay_buffer xarm_sim xarm_driver camera teleop actor learner coder_demo_bag coder_experiment
  coder_policy_act coder_sim_view
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch config urdf rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
