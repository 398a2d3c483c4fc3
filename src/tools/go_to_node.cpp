// go_to_node: sends a goal to the navigator's go_to_node action and prints its progress.
//   rosrun rfid_stereo_nav go_to_node F [--timeout-s 300]   (wall-clock seconds)
// Exit code: 0 arrived, 1 aborted, cancelled or timed out, 2 bad arguments.
#include "rfid_stereo_nav/GoToNodeAction.h"

#include <actionlib/client/simple_action_client.h>
#include <ros/ros.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{

int usage()
{
  std::fprintf(stderr, "usage: go_to_node NODE_ID [--timeout-s SECONDS]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "go_to_node", ros::init_options::AnonymousName);
  std::string node_id;
  double timeout_s = 300.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--timeout-s" && i + 1 < argc) {
      char* end = nullptr;
      timeout_s = std::strtod(argv[++i], &end);
      if (end == argv[i] || *end != '\0' || !(timeout_s > 0.0)) return usage();
    } else if (!a.empty() && a[0] != '-' && node_id.empty()) {
      node_id = a;
    } else {
      return usage();
    }
  }
  if (node_id.empty()) return usage();

  actionlib::SimpleActionClient<rfid_stereo_nav::GoToNodeAction> client("go_to_node", true);
  if (!client.waitForServer(ros::Duration(30.0))) {
    std::fprintf(stderr,
                 "go_to_node: no action server go_to_node after 30 s (is the navigator running?)\n");
    return 1;
  }
  rfid_stereo_nav::GoToNodeGoal goal;
  goal.node_id = node_id;
  std::string last;
  client.sendGoal(
      goal, actionlib::SimpleActionClient<rfid_stereo_nav::GoToNodeAction>::SimpleDoneCallback(),
      actionlib::SimpleActionClient<rfid_stereo_nav::GoToNodeAction>::SimpleActiveCallback(),
      [&last](const rfid_stereo_nav::GoToNodeFeedbackConstPtr& f) {
        std::string ahead;
        for (const std::string& n : f->remaining_route) ahead += " " + n;
        const std::string line =
            "at " + f->current_node + ", ahead:" + ahead + " (" + f->state + ")";
        if (line != last) std::printf("%s, %.1f m to go\n", line.c_str(), f->distance_remaining_m);
        std::fflush(stdout);
        last = line;
      });
  // Wall-clock: in simulation the clock stops with the simulator, and a wait in ROS time
  // would then never end.
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && !client.getState().isDone() && ros::WallTime::now() < deadline)
    ros::WallDuration(0.1).sleep();
  if (!client.getState().isDone()) {
    client.cancelGoal();
    std::fprintf(stderr, "go_to_node: no result after %.0f s: cancelled\n", timeout_s);
    return 1;
  }
  const auto result = client.getResult();
  const actionlib::SimpleClientGoalState state = client.getState();
  std::printf("%s: %s (last node %s)\n", state.toString().c_str(), result->message.c_str(),
              result->final_node.c_str());
  return state == actionlib::SimpleClientGoalState::SUCCEEDED ? 0 : 1;
}
