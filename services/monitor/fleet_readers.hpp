// What auv_monitor reads: the four flight topics (with the recorder's QoS) and the events of every
// vehicle it was asked for (--vehicle, or all), taken into the view with their receive time.
#pragma once

#include "auv/common/dds.hpp"
#include "auv/common/tool.hpp"
#include "fleet_view.hpp"

namespace auv::monitor {

class FleetReaders {
 public:
  FleetReaders(dds::Participant& participant, dds::Signal& signal)
      : states_(participant, signal, kProfile),
        targets_(participant, signal, kProfile),
        refs_(participant, signal, kProfile),
        rudders_(participant, signal, kProfile),
        events_(participant, signal) {}

  // Every sample that arrived, of the vehicles the tool was asked for, into the view at now_s.
  void take(FleetView& view, const ToolSetup& setup, double now_s) {
    while (auto m = states_.take())
      if (setup.wants(m->vehicle_id())) view.on_state(*m, now_s);
    while (auto m = targets_.take())
      if (setup.wants(m->vehicle_id())) view.on_target(*m, now_s);
    while (auto m = refs_.take())
      if (setup.wants(m->vehicle_id())) view.on_ref(*m, now_s);
    while (auto m = rudders_.take())
      if (setup.wants(m->vehicle_id())) view.on_rudder(*m, now_s);
    while (auto m = events_.take())
      if (setup.wants(m->vehicle_id())) view.on_event(*m, now_s);
  }

 private:
  static constexpr const char* kProfile = "recorder_reader";
  dds::Reader<msg::VehicleState> states_;
  dds::Reader<msg::TargetContact> targets_;
  dds::Reader<msg::HeadingReference> refs_;
  dds::Reader<msg::RudderCommand> rudders_;
  dds::Reader<msg::MissionEvent> events_;
};

}  // namespace auv::monitor
