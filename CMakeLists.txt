cmake_minimum_required(VERSION 3.16)
project(rfid_stereo_nav)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# The sanitizer build of the core tests (scripts/test) sets this, with the build type
# Sanitize: -O1 as AddressSanitizer advises, line tables only for its reports, assertions on.
# It compiles in half the time of RelWithDebInfo (-O2 -g).
option(RSN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(CMAKE_C_FLAGS_SANITIZE "-O1 -g1")
set(CMAKE_CXX_FLAGS_SANITIZE "-O1 -g1")
if(RSN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

set(RSN_CATKIN_COMPONENTS
  roscpp nodelet pluginlib std_msgs geometry_msgs nav_msgs visualization_msgs
  diagnostic_msgs diagnostic_updater tf2 tf2_ros tf2_geometry_msgs rosbag std_srvs
  sensor_msgs rosgraph_msgs cv_bridge image_geometry message_filters message_generation
  actionlib actionlib_msgs)
find_package(catkin REQUIRED COMPONENTS ${RSN_CATKIN_COMPONENTS})
find_package(mrpt-containers REQUIRED)
find_package(mrpt-math REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(benchmark QUIET)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d objdetect aruco)

add_message_files(FILES
  RfidReading.msg
  RfidInventory.msg
  TagEstimate.msg
  TagEstimateArray.msg
  GroundTruthObject.msg
  GroundTruthObjectArray.msg
  DetectedObject.msg
  DetectedObjectArray.msg)
add_action_files(FILES GoToNode.action)
generate_messages(DEPENDENCIES std_msgs geometry_msgs sensor_msgs actionlib_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rfid_stereo_nav_core_rfid rfid_stereo_nav_ros
  CATKIN_DEPENDS message_runtime roscpp nodelet std_msgs geometry_msgs nav_msgs
                 visualization_msgs diagnostic_msgs tf2_ros sensor_msgs actionlib_msgs)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

# Warnings are errors on the project's own code; third-party headers are SYSTEM.
function(rsn_strict target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
endfunction()

# ---------------------------------------------------------------- core (ROS-free)
add_library(rfid_stereo_nav_core_common
  src/core/common/crc16.cpp
  src/core/common/json.cpp
  src/core/common/yaml_params.cpp)
target_link_libraries(rfid_stereo_nav_core_common PUBLIC yaml-cpp)
rsn_strict(rfid_stereo_nav_core_common)

add_library(rfid_stereo_nav_core_drivers
  src/core/drivers/des_amplifier.cpp
  src/core/drivers/des_protocol.cpp
  src/core/drivers/rfid_protocol.cpp
  src/core/drivers/rfid_reader.cpp
  src/core/drivers/rfid_reader_config.cpp
  src/core/drivers/serial_port.cpp
  src/core/drivers/tag_memory.cpp
  src/core/drivers/tag_memory_cache.cpp
  src/core/drivers/tag_registry.cpp)
target_link_libraries(rfid_stereo_nav_core_drivers PUBLIC rfid_stereo_nav_core_common util)
rsn_strict(rfid_stereo_nav_core_drivers)

add_library(rfid_stereo_nav_core_base
  src/core/base/base_controller.cpp
  src/core/base/base_driver_config.cpp
  src/core/base/des_motor_amplifier.cpp
  src/core/base/diff_drive.cpp
  src/core/base/odometry.cpp)
target_link_libraries(rfid_stereo_nav_core_base PUBLIC rfid_stereo_nav_core_drivers)
rsn_strict(rfid_stereo_nav_core_base)

add_library(rfid_stereo_nav_core_rfid
  src/core/rfid/cycle_csv.cpp
  src/core/rfid/detection_buffer.cpp
  src/core/rfid/detection_trajectory.cpp
  src/core/rfid/sensor_model.cpp
  src/core/rfid/sensor_model_fit.cpp
  src/core/rfid/simplified_sensor_model.cpp
  src/core/rfid/table_sensor_model.cpp
  src/core/rfid/tag_posterior.cpp
  src/core/rfid/tag_tracker.cpp
  src/core/rfid/tracker_config.cpp)
target_link_libraries(rfid_stereo_nav_core_rfid PUBLIC
  rfid_stereo_nav_core_drivers mrpt::containers mrpt::math)
rsn_strict(rfid_stereo_nav_core_rfid)

add_library(rfid_stereo_nav_core_sim
  src/core/sim/clearance.cpp
  src/core/sim/des_simulator.cpp
  src/core/sim/giving_way_walkers.cpp
  src/core/sim/device_server.cpp
  src/core/sim/rfid_pass.cpp
  src/core/sim/rfid_reader_simulator.cpp
  src/core/sim/rfid_truth_model.cpp
  src/core/sim/world.cpp
  src/core/sim/rfid_experiment.cpp
  src/core/sim/frame_worker.cpp
  src/core/sim/rfid_scene.cpp
  src/core/sim/robot_simulator.cpp
  src/core/sim/sim_base.cpp)
target_link_libraries(rfid_stereo_nav_core_sim PUBLIC rfid_stereo_nav_core_rfid
  rfid_stereo_nav_core_base)
rsn_strict(rfid_stereo_nav_core_sim)

# The stereo renderer: the only part of the simulator that needs OpenCV.
add_library(rfid_stereo_nav_core_render
  src/core/sim/marker_pattern.cpp
  src/core/sim/perception_scenes.cpp
  src/core/sim/scene.cpp
  src/core/sim/simulator_config.cpp
  src/core/sim/stereo_renderer.cpp)
target_include_directories(rfid_stereo_nav_core_render SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(rfid_stereo_nav_core_render PUBLIC rfid_stereo_nav_core_sim ${OpenCV_LIBS})
rsn_strict(rfid_stereo_nav_core_render)

# The evaluator's metrics: ground truth against the stack's estimates (metrics.json).
add_library(rfid_stereo_nav_core_eval
  src/core/eval/contact.cpp
  src/core/eval/run_metrics.cpp)
target_link_libraries(rfid_stereo_nav_core_eval PUBLIC rfid_stereo_nav_core_sim)
rsn_strict(rfid_stereo_nav_core_eval)

# Stereo perception: disparity, segmentation, poses and the per-frame pipeline.
add_library(rfid_stereo_nav_core_perception
  src/core/perception/colour_blobs.cpp
  src/core/perception/disparity_io.cpp
  src/core/perception/hog_people.cpp
  src/core/perception/landmark_detector.cpp
  src/core/perception/near_field.cpp
  src/core/perception/near_field_config.cpp
  src/core/perception/obstacle_measurement.cpp
  src/core/perception/obstacle_pose.cpp
  src/core/perception/perception_config.cpp
  src/core/perception/perception_pipeline.cpp
  src/core/perception/person_detector.cpp
  src/core/perception/region_of_interest.cpp
  src/core/perception/roi_depth.cpp
  src/core/perception/search_region.cpp
  src/core/perception/stereo_matcher.cpp)
target_include_directories(rfid_stereo_nav_core_perception SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(rfid_stereo_nav_core_perception PUBLIC rfid_stereo_nav_core_drivers
  ${OpenCV_LIBS})
rsn_strict(rfid_stereo_nav_core_perception)

add_library(rfid_stereo_nav_core_nav
  src/core/nav/closed_form_pose.cpp
  src/core/nav/landmark_pose.cpp
  src/core/nav/least_squares_pose.cpp
  src/core/nav/pose_ekf.cpp
  src/core/nav/route_navigator.cpp
  src/core/nav/topological_map.cpp
  src/core/nav/waypoint_tracker.cpp)
target_link_libraries(rfid_stereo_nav_core_nav PUBLIC rfid_stereo_nav_core_base mrpt::math)
rsn_strict(rfid_stereo_nav_core_nav)

# Local obstacle avoidance: the only core library that needs OMPL.
find_package(ompl REQUIRED)
add_library(rfid_stereo_nav_core_planning
  src/core/planning/avoidance_decision.cpp
  src/core/planning/avoidance_geometry.cpp
  src/core/planning/avoidance_executor.cpp
  src/core/planning/avoidance_params.cpp
  src/core/planning/avoidance_supervisor.cpp
  src/core/planning/command_guard.cpp
  src/core/planning/command_safety.cpp
  src/core/planning/dubins_curve.cpp
  src/core/planning/dubins_segment.cpp
  src/core/planning/footprint_box.cpp
  src/core/planning/local_planner.cpp
  src/core/planning/navigator_config.cpp
  src/core/planning/near_field_limit.cpp
  src/core/planning/obstacle_looks.cpp
  src/core/planning/obstacle_memory.cpp
  src/core/planning/person_looks.cpp
  src/core/planning/person_tracks.cpp
  src/core/planning/yield_decider.cpp
  src/core/planning/yield_planner.cpp)
target_include_directories(rfid_stereo_nav_core_planning SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(rfid_stereo_nav_core_planning PUBLIC rfid_stereo_nav_core_nav
  ${OMPL_LIBRARIES})
rsn_strict(rfid_stereo_nav_core_planning)

# Landmark localization: markers (perception) into poses (nav), fused with odometry.
add_library(rfid_stereo_nav_core_localization
  src/core/localization/landmark_localizer.cpp
  src/core/localization/landmark_localizer_config.cpp
  src/core/localization/landmark_observations.cpp)
target_link_libraries(rfid_stereo_nav_core_localization PUBLIC rfid_stereo_nav_core_perception
  rfid_stereo_nav_core_nav)
rsn_strict(rfid_stereo_nav_core_localization)

# The closed-loop navigation trial (scripts/eval navigation): everything together, in simulation.
add_library(rfid_stereo_nav_core_eval_navigation src/core/eval/navigation_trial.cpp)
target_link_libraries(rfid_stereo_nav_core_eval_navigation PUBLIC
  rfid_stereo_nav_core_localization rfid_stereo_nav_core_planning rfid_stereo_nav_core_render
  rfid_stereo_nav_core_eval)
rsn_strict(rfid_stereo_nav_core_eval_navigation)

# ---------------------------------------------------------------- ros tier
add_library(rfid_stereo_nav_ros
  src/ros/avoidance_feeds.cpp
  src/ros/conversions.cpp
  src/ros/inventory_conversions.cpp
  src/ros/navigation_conversions.cpp
  src/ros/nodelet_startup.cpp
  src/ros/perception_conversions.cpp
  src/ros/sim_conversions.cpp
  src/ros/stereo_frame_publisher.cpp
  src/ros/stereo_subscription.cpp
  src/ros/tf_lookups.cpp)
target_link_libraries(rfid_stereo_nav_ros PUBLIC rfid_stereo_nav_core_rfid rfid_stereo_nav_core_base
  rfid_stereo_nav_core_render rfid_stereo_nav_core_perception rfid_stereo_nav_core_nav
  rfid_stereo_nav_core_planning ${catkin_LIBRARIES})
add_dependencies(rfid_stereo_nav_ros ${PROJECT_NAME}_generate_messages_cpp)
rsn_strict(rfid_stereo_nav_ros)

# ---------------------------------------------------------------- nodelets (one plugin library)
add_library(rfid_stereo_nav_nodelets
  src/nodelets/base_driver_nodelet.cpp
  src/nodelets/landmark_localizer_nodelet.cpp
  src/nodelets/navigator_nodelet.cpp
  src/nodelets/near_field_nodelet.cpp
  src/nodelets/perception_nodelet.cpp
  src/nodelets/rfid_reader_nodelet.cpp
  src/nodelets/simulator_nodelet.cpp
  src/nodelets/tag_localizer_nodelet.cpp
  src/nodelets/waypoint_follower_nodelet.cpp)
target_link_libraries(rfid_stereo_nav_nodelets PUBLIC rfid_stereo_nav_ros rfid_stereo_nav_core_nav
  rfid_stereo_nav_core_planning rfid_stereo_nav_core_localization
  ${catkin_LIBRARIES})
rsn_strict(rfid_stereo_nav_nodelets)

# ---------------------------------------------------------------- tools
function(rsn_tool name)
  add_executable(${name} src/tools/${name}.cpp)
  target_link_libraries(${name} ${ARGN})
  rsn_strict(${name})
endfunction()
rsn_tool(localize_tags rfid_stereo_nav_ros)
rsn_tool(fit_sensor_model rfid_stereo_nav_core_rfid)
rsn_tool(simulate_rfid rfid_stereo_nav_core_sim)
rsn_tool(eval_rfid rfid_stereo_nav_core_sim)
rsn_tool(make_rfid_bag rfid_stereo_nav_core_sim rfid_stereo_nav_ros)
rsn_tool(tag_memory rfid_stereo_nav_core_drivers)
rsn_tool(sim_devices rfid_stereo_nav_core_sim)
rsn_tool(render_view rfid_stereo_nav_core_render)
rsn_tool(stereo_depth rfid_stereo_nav_core_perception)
rsn_tool(landmark_detect rfid_stereo_nav_core_perception)
rsn_tool(eval_perception rfid_stereo_nav_core_perception rfid_stereo_nav_core_render)
rsn_tool(train_person_model rfid_stereo_nav_core_perception rfid_stereo_nav_core_render)
rsn_tool(evaluator rfid_stereo_nav_core_eval rfid_stereo_nav_ros)
rsn_tool(go_to_node rfid_stereo_nav_ros)
rsn_tool(eval_navigation rfid_stereo_nav_core_eval_navigation)
add_dependencies(go_to_node ${PROJECT_NAME}_generate_messages_cpp)
add_dependencies(evaluator ${PROJECT_NAME}_generate_messages_cpp)

# ---------------------------------------------------------------- benchmarks
if(benchmark_FOUND)
  add_executable(rfid_bench bench/rfid_bench.cpp)
  target_link_libraries(rfid_bench rfid_stereo_nav_core_sim benchmark::benchmark)
  target_compile_definitions(rfid_bench PRIVATE RSN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(drivers_bench bench/drivers_bench.cpp)
  target_link_libraries(drivers_bench rfid_stereo_nav_core_sim rfid_stereo_nav_core_base
    benchmark::benchmark)
  target_compile_definitions(drivers_bench PRIVATE RSN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  rsn_strict(drivers_bench)
  add_executable(sim_bench bench/sim_bench.cpp)
  target_link_libraries(sim_bench rfid_stereo_nav_core_render benchmark::benchmark)
  target_compile_definitions(sim_bench PRIVATE RSN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  rsn_strict(sim_bench)
  add_executable(perception_bench bench/perception_bench.cpp)
  target_link_libraries(perception_bench rfid_stereo_nav_core_perception rfid_stereo_nav_core_render
    benchmark::benchmark)
  target_compile_definitions(perception_bench PRIVATE RSN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  rsn_strict(perception_bench)
  rsn_strict(rfid_bench)
  # Navigation: one executable from several files (routes, poses, avoidance).
  add_executable(navigation_bench bench/route_bench.cpp bench/pose_bench.cpp
    bench/avoidance_bench.cpp)
  target_link_libraries(navigation_bench rfid_stereo_nav_core_planning benchmark::benchmark_main)
  target_compile_definitions(navigation_bench PRIVATE RSN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  rsn_strict(navigation_bench)
endif()

# ---------------------------------------------------------------- tests
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # rsn_gtest(NAME [SANITIZE] [SOURCES file...] LIBS lib...): the gtest test/unit/NAME_test.cpp
  # (and SOURCES), linked to LIBS only, run from the package root with RSN_SOURCE_DIR defined.
  # SANITIZE adds it to core_unit_tests, the ROS-free tests scripts/test reruns under ASan/UBSan.
  function(rsn_gtest name)
    cmake_parse_arguments(ARG "SANITIZE" "" "SOURCES;LIBS" ${ARGN})
    catkin_add_gtest(${name}_test test/unit/${name}_test.cpp ${ARG_SOURCES}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name}_test ${ARG_LIBS} ${GTEST_MAIN_LIBRARIES})
    target_compile_definitions(${name}_test PRIVATE RSN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    rsn_strict(${name}_test)
    if(ARG_SANITIZE)
      set_property(GLOBAL APPEND PROPERTY RSN_SANITIZED_TESTS ${name}_test)
    endif()
  endfunction()

  # Byte-level pieces: CRC, JSON, YAML parameters.
  rsn_gtest(crc16 SANITIZE LIBS rfid_stereo_nav_core_common)
  rsn_gtest(json SANITIZE LIBS rfid_stereo_nav_core_common)
  rsn_gtest(yaml_params SANITIZE LIBS rfid_stereo_nav_core_base)

  # Drivers: serial line, protocols, tag memory and registry.
  rsn_gtest(tag_memory SANITIZE LIBS rfid_stereo_nav_core_drivers)
  rsn_gtest(serial_port SANITIZE LIBS rfid_stereo_nav_core_drivers)
  rsn_gtest(des_protocol SANITIZE LIBS rfid_stereo_nav_core_drivers)
  rsn_gtest(rfid_protocol SANITIZE LIBS rfid_stereo_nav_core_drivers)
  rsn_gtest(tag_memory_cache SANITIZE LIBS rfid_stereo_nav_core_drivers)
  rsn_gtest(tag_registry SANITIZE LIBS rfid_stereo_nav_core_base)

  # The base: kinematics, odometry, the controller; against the emulated amplifiers.
  rsn_gtest(diff_drive SANITIZE LIBS rfid_stereo_nav_core_base)
  rsn_gtest(odometry SANITIZE LIBS rfid_stereo_nav_core_base)
  rsn_gtest(base_controller SANITIZE LIBS rfid_stereo_nav_core_base)
  rsn_gtest(des_amplifier SANITIZE LIBS rfid_stereo_nav_core_sim)
  rsn_gtest(des_simulator SANITIZE LIBS rfid_stereo_nav_core_sim)
  rsn_gtest(rfid_reader SANITIZE LIBS rfid_stereo_nav_core_sim)
  rsn_gtest(base_end_to_end SANITIZE LIBS rfid_stereo_nav_core_sim)

  # RFID tag localization.
  rsn_gtest(detection_buffer SANITIZE LIBS rfid_stereo_nav_core_rfid)
  rsn_gtest(sensor_model SANITIZE LIBS rfid_stereo_nav_core_rfid)
  rsn_gtest(table_sensor_model SANITIZE LIBS rfid_stereo_nav_core_rfid)
  rsn_gtest(tag_tracker SANITIZE LIBS rfid_stereo_nav_core_rfid)
  rsn_gtest(detection_trajectory SANITIZE LIBS rfid_stereo_nav_core_rfid)
  rsn_gtest(sensor_model_fit SANITIZE LIBS rfid_stereo_nav_core_rfid)
  rsn_gtest(cycle_csv SANITIZE LIBS rfid_stereo_nav_core_rfid)
  rsn_gtest(tag_posterior SANITIZE LIBS rfid_stereo_nav_core_base rfid_stereo_nav_core_rfid)

  # The simulator and its truth models.
  rsn_gtest(rfid_truth_model SANITIZE LIBS rfid_stereo_nav_core_sim)
  rsn_gtest(rfid_localization SANITIZE LIBS rfid_stereo_nav_core_sim)
  rsn_gtest(world SANITIZE LIBS rfid_stereo_nav_core_sim)
  rsn_gtest(sim_base SANITIZE LIBS rfid_stereo_nav_core_sim)
  rsn_gtest(rfid_scene SANITIZE LIBS rfid_stereo_nav_core_sim)
  rsn_gtest(robot_simulator SANITIZE LIBS rfid_stereo_nav_core_sim)
  rsn_gtest(frame_worker SANITIZE LIBS rfid_stereo_nav_core_sim)
  rsn_gtest(giving_way_walkers SANITIZE LIBS rfid_stereo_nav_core_sim)
  rsn_gtest(run_metrics SANITIZE LIBS rfid_stereo_nav_core_eval)

  # Landmark poses and routes.
  rsn_gtest(waypoint_tracker SANITIZE LIBS rfid_stereo_nav_core_nav)
  rsn_gtest(route_navigator SANITIZE LIBS rfid_stereo_nav_core_nav)
  rsn_gtest(pose_ekf SANITIZE LIBS rfid_stereo_nav_core_nav)
  rsn_gtest(topological_map SANITIZE LIBS rfid_stereo_nav_core_nav rfid_stereo_nav_core_sim)
  rsn_gtest(landmark_pose SANITIZE LIBS rfid_stereo_nav_core_nav rfid_stereo_nav_core_sim)
  # The configuration files the launch files load, each through its loader.
  rsn_gtest(config_files SANITIZE LIBS rfid_stereo_nav_core_localization
    rfid_stereo_nav_core_planning rfid_stereo_nav_core_render)
  # docs/nodes.md against the config loaders and the nodes' sources.
  rsn_gtest(nodes_doc SANITIZE SOURCES test/unit/nodes_doc.cpp LIBS
    rfid_stereo_nav_core_localization rfid_stereo_nav_core_planning rfid_stereo_nav_core_render)
  get_property(RSN_SANITIZED_TESTS GLOBAL PROPERTY RSN_SANITIZED_TESTS)
  add_custom_target(core_unit_tests DEPENDS ${RSN_SANITIZED_TESTS})

  # Stereo perception, on rendered scenes.
  rsn_gtest(stereo_renderer LIBS rfid_stereo_nav_core_render)
  rsn_gtest(obstacle_measurement LIBS rfid_stereo_nav_core_perception)
  foreach(t stereo_matcher obstacle_detection perception_pipeline person_detector
      landmark_detector near_field)
    rsn_gtest(${t} LIBS rfid_stereo_nav_core_perception rfid_stereo_nav_core_render)
  endforeach()
  # The CLI test runs the built tool.
  add_dependencies(landmark_detector_test landmark_detect)
  target_compile_definitions(landmark_detector_test PRIVATE
    RSN_LANDMARK_DETECT="$<TARGET_FILE:landmark_detect>")
  # Real data, fetched into the build folder by scripts/fetch_middlebury.
  rsn_gtest(middlebury LIBS rfid_stereo_nav_core_perception)
  target_compile_definitions(middlebury_test PRIVATE
    RSN_MIDDLEBURY_DIR="${CMAKE_BINARY_DIR}/data/middlebury")

  # Local avoidance and the navigator's pieces.
  foreach(t avoidance_geometry command_guard command_safety dubins_curve footprint_box local_planner
      yield_planner
      near_field_limit navigator_config obstacle_memory person_looks person_tracks
      avoidance_supervisor)
    rsn_gtest(${t} LIBS rfid_stereo_nav_core_planning)
  endforeach()
  rsn_gtest(shipped_maps LIBS rfid_stereo_nav_core_planning rfid_stereo_nav_core_sim)
  # Landmark localization and the closed-loop trial.
  rsn_gtest(landmark_localizer LIBS rfid_stereo_nav_core_localization rfid_stereo_nav_core_render)
  rsn_gtest(navigation_trial LIBS rfid_stereo_nav_core_eval_navigation)

  # The ROS tier's conversions.
  rsn_gtest(ros_conversions LIBS rfid_stereo_nav_ros)

  # Generic rostest checkers (gtest executables run by the .test files, not tests of their own).
  foreach(checker tag_estimate_checker rosout_checker driver_checker sim_checker)
    catkin_add_executable_with_gtest(${checker} test/ros/checkers/${checker}.cpp EXCLUDE_FROM_ALL)
    target_link_libraries(${checker} rfid_stereo_nav_ros ${catkin_LIBRARIES})
    add_dependencies(tests ${checker})
    rsn_strict(${checker})
  endforeach()

  add_rostest(test/ros/tag_localizer_bag.test)
  add_rostest(test/ros/drivers_sim_devices.test)
  add_rostest(test/ros/tag_localizer_bad_config.test)
  add_rostest(test/ros/sim_short_drive.test)
  add_rostest(test/ros/tag_localizer_sim_bag.test)
  add_rostest(test/ros/perception_bad_input.test)
  add_rostest(test/ros/navigation_sim.test)
endif()
