// go_to_node: sends a goal to the navigator's go_to_node action and prints its progress.
//   rosrun rfid_stereo_nav go_to_node F [--timeout-s 300]   (wall-clock seconds)
// Exit code: 0 arrived, 1 aborted, cancelled or timed out, 2 bad arguments.
#include "rfid_stereo_nav/GoToNodeAction.h"

#include <actionlib/client/simple_action_client.h>
#include <ros/ros.h>

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

namespace
{

int usage()
{
  std::fprintf(stderr, "usage: go_to_node NODE_ID [--timeout-s SECONDS]\n");
  return 2;
}

using Client = actionlib::SimpleActionClient<rfid_stereo_nav::GoToNodeAction>;

struct Options
{
  std::string node_id;
  double timeout_s = 300.0;  ///< wall-clock [s]
};

/// The options of the command line (after ros::init took its own), or nothing when they are
/// not NODE_ID [--timeout-s SECONDS > 0] (the caller prints the usage).
std::optional<Options> parseArgs(int argc, char** argv)
{
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--timeout-s" && i + 1 < argc) {
      char* end = nullptr;
      o.timeout_s = std::strtod(argv[++i], &end);
      if (end == argv[i] || *end != '\0' || !(o.timeout_s > 0.0)) return std::nullopt;
    } else if (!a.empty() && a[0] != '-' && o.node_id.empty()) {
      o.node_id = a;
    } else {
      return std::nullopt;
    }
  }
  if (o.node_id.empty()) return std::nullopt;
  return o;
}

/// How the goal ended.
struct Result
{
  bool server_found = false;
  bool done = false;  ///< a result came before the timeout (otherwise the goal was cancelled)
  actionlib::SimpleClientGoalState state{actionlib::SimpleClientGoalState::LOST};
  std::string message, final_node;  ///< the action's result, when done
};

/// Sends the goal through @p client and waits for its result, printing each new feedback line
/// as it comes; cancels the goal after the timeout.
Result run(const Options& o, Client& client)
{
  Result r;
  r.server_found = client.waitForServer(ros::Duration(30.0));
  if (!r.server_found) return r;
  rfid_stereo_nav::GoToNodeGoal goal;
  goal.node_id = o.node_id;
  std::string last;
  client.sendGoal(goal, Client::SimpleDoneCallback(), Client::SimpleActiveCallback(),
                  [&last](const rfid_stereo_nav::GoToNodeFeedbackConstPtr& f) {
                    std::string ahead;
                    for (const std::string& n : f->remaining_route) ahead += " " + n;
                    const std::string line =
                        "at " + f->current_node + ", ahead:" + ahead + " (" + f->state + ")";
                    if (line != last)
                      std::printf("%s, %.1f m to go\n", line.c_str(), f->distance_remaining_m);
                    std::fflush(stdout);
                    last = line;
                  });
  // Wall-clock: in simulation the clock stops with the simulator, and a wait in ROS time
  // would then never end.
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(o.timeout_s);
  while (ros::ok() && !client.getState().isDone() && ros::WallTime::now() < deadline)
    ros::WallDuration(0.1).sleep();
  r.done = client.getState().isDone();
  if (!r.done) {
    client.cancelGoal();
    return r;
  }
  const auto result = client.getResult();
  r.state = client.getState();
  r.message = result->message;
  r.final_node = result->final_node;
  return r;
}

/// Prints how the goal ended; returns the exit code (0 arrived, 1 otherwise).
int report(const Result& r, const Options& o)
{
  if (!r.server_found) {
    std::fprintf(
        stderr, "go_to_node: no action server go_to_node after 30 s (is the navigator running?)\n");
    return 1;
  }
  if (!r.done) {
    std::fprintf(stderr, "go_to_node: no result after %.0f s: cancelled\n", o.timeout_s);
    return 1;
  }
  std::printf("%s: %s (last node %s)\n", r.state.toString().c_str(), r.message.c_str(),
              r.final_node.c_str());
  return r.state == actionlib::SimpleClientGoalState::SUCCEEDED ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "go_to_node", ros::init_options::AnonymousName);
  const std::optional<Options> options = parseArgs(argc, argv);
  if (!options) return usage();
  Client client("go_to_node", true);
  return report(run(*options, client), *options);
}
