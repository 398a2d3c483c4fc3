// rosout_checker: rostest checker that a log message of a given level, containing every
// expected substring, reaches /rosout; optionally that a topic is NOT advertised.
//
// Parameters (private): ~level (debug|info|warn|error|fatal), ~expect (list of substrings),
// ~timeout_s [s, wall], ~absent_topic (a topic nobody may publish, e.g. of a node that
// refused to start).

#include <gtest/gtest.h>
#include <ros/master.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>

#include <map>
#include <string>
#include <vector>

namespace
{

TEST(RosoutChecker, ExpectedMessageIsLogged)
{
  ros::NodeHandle nh, pnh("~");
  const std::map<std::string, std::uint8_t> levels{{"debug", rosgraph_msgs::Log::DEBUG},
                                                   {"info", rosgraph_msgs::Log::INFO},
                                                   {"warn", rosgraph_msgs::Log::WARN},
                                                   {"error", rosgraph_msgs::Log::ERROR},
                                                   {"fatal", rosgraph_msgs::Log::FATAL}};
  const std::string level_name = pnh.param<std::string>("level", "error");
  ASSERT_TRUE(levels.count(level_name)) << "bad ~level " << level_name;
  const std::uint8_t level = levels.at(level_name);
  std::vector<std::string> expect;
  ASSERT_TRUE(pnh.getParam("expect", expect)) << "~expect (list of strings) is required";
  const double timeout_s = pnh.param("timeout_s", 30.0);
  const std::string absent_topic = pnh.param<std::string>("absent_topic", "");

  std::string found;
  ros::Subscriber sub =
      nh.subscribe<rosgraph_msgs::Log>("/rosout", 100, [&](const rosgraph_msgs::Log::ConstPtr& m) {
        if (m->level != level) return;
        for (const std::string& e : expect) {
          if (m->msg.find(e) == std::string::npos) return;
        }
        found = m->msg;
      });
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && found.empty() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
  EXPECT_FALSE(found.empty()) << "no " << level_name << " message with all expected substrings";
  if (!absent_topic.empty()) {
    ros::master::V_TopicInfo topics;
    ASSERT_TRUE(ros::master::getTopics(topics));
    for (const ros::master::TopicInfo& t : topics) {
      EXPECT_NE(t.name, absent_topic) << absent_topic << " is published";
    }
  }
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "rosout_checker");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
