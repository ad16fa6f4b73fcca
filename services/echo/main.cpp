// auv_echo: prints the samples of one topic as they arrive (as `ros2 topic echo` does), or lists what
// is on the domain (--list). A reader only: it writes nothing, and announces itself as auv_echo
// (never a vehicle side, never counted as serving a vehicle). The reader and printing are
// TopicEcho's, the listing discovery_list's; main asks, waits and says how it ended.
#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "auv/common/runtime.hpp"
#include "auv/common/tool.hpp"
#include "discovery_list.hpp"
#include "echo_info.hpp"
#include "echo_request.hpp"
#include "topic_echo.hpp"

int main(int argc, char** argv) {
  using Clock = std::chrono::steady_clock;
  namespace echo = auv::echo;
  const auv::ProgramInfo info = auv::echo_info();
  const auv::CommandLine cli(info, argc, argv, 0, 1);
  auv::ToolSetup setup = auv::setup_tool(cli, info.name);
  const bool listing = cli.flag("list");
  if (listing == (cli.positional().size() == 1))
    cli.usage_error(listing ? "--list takes no TOPIC" : "a TOPIC is required (or --list)");
  const long count = cli.integer_or("count", 0, 1, 1L << 40);
  const long timeout_s = cli.integer_or("timeout", 0, 1, 1L << 30);
  auv::install_stop_handlers();
  try {
    if (listing) return echo::list_endpoints(setup, cli, info.name);
    const std::string topic = cli.positional()[0];
    if (!echo::known_topic(topic)) cli.usage_error(echo::unknown_topic_text(topic));
    auv::dds::Participant participant(setup.dds, info.name);
    auv::dds::Signal signal;
    const std::unique_ptr<echo::TopicEcho> reader =
        echo::echo_for(topic, participant, signal, cli.value_or("profile", ""));
    if (!reader) throw std::logic_error("no reader for " + topic);
    const bool json = cli.flag("json");
    const auto until = timeout_s ? Clock::now() + std::chrono::seconds(timeout_s) : Clock::time_point::max();
    long printed = 0;
    while (!auv::stop_requested() && (count == 0 || printed < count) && Clock::now() < until) {
      signal.wait_until(std::min(until, Clock::now() + std::chrono::milliseconds(100)));
      printed += reader->drain(setup, json, count ? count - printed : 0);
    }
    if (const auto missing = echo::shortfall(printed, count, topic, auv::stop_requested(), timeout_s)) {
      std::cerr << "auv_echo: " << *missing << std::endl;
      return auv::kExitFailure;
    }
    return auv::kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "auv_echo: " << e.what() << std::endl;
    return auv::kExitFailure;
  }
}
