// rostest helper (issue 6 item 5: "a fuzz test throws random and mutated bytes at every channel
// and every node survives"): while a team runs, publishes on every LCM channel of the team, each
// period and per channel: random bytes; a valid message with a wrong fingerprint and a mutated
// copy; a valid message with the team's fingerprint from a robot id outside the team and a
// mutated copy; a valid message of another team. None of them is a forgery the team could accept
// (no message with the team's fingerprint and a member's id), so the run must end exactly as
// without the fuzz; the planners must count every buffer as dropped.
// Parameters: ~scenario, ~seed (the run's), ~allocator ("maxsum"), ~local_resolution (true),
// ~external_tasks (false): as the planners, to compute their fingerprint; ~team (0), ~lcm_url,
// ~rate (Hz, 20), ~fuzz_seed (1), ~max_bytes (600).

#include <ros/ros.h>

#include <random>

#include "../attacks/team_outsider.hpp"
#include "dtpp/comm/fuzz.hpp"
#include "dtpp/comm/lcm_transport.hpp"
#include "dtpp/core/error.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "fuzz_node");
  ros::NodeHandle pnh("~");
  try {
    const dtpp::ParamLoader p(pnh);
    const dtpp::test::TeamOutsider outsider = dtpp::test::teamOutsider(p);
    const dtpp::Scenario& sc = outsider.scenario;
    const double rate = p.getInRange("rate", 20.0, 0.1, 1000.0);
    const int max_bytes = static_cast<int>(p.getInRange("max_bytes", 600, 8, 65536));
    dtpp::TransportConfig cfg = outsider.config;
    cfg.self_id = 1000;  // never a robot of the test scenarios
    for (const dtpp::AgentSpec& a : sc.agents) {
      if (a.id == cfg.self_id) {
        p.fail("scenario", outsider.scenario_path, "robot id 1000 is reserved for the fuzzer");
      }
    }
    dtpp::LcmTransportOptions lcm;
    lcm.url = p.get<std::string>("lcm_url", lcm.url);
    dtpp::LcmTransport transport(cfg, lcm);

    dtpp::TransportConfig wrong = cfg, foreign = cfg;
    wrong.fingerprint = cfg.fingerprint ^ 0x5DEECE66DLL;
    foreign.team = cfg.team + 1;
    std::mt19937_64 rng(static_cast<std::uint64_t>(p.get<int>("fuzz_seed", 1)));
    std::uniform_int_distribution<std::size_t> robot(0, sc.agents.size() - 1);
    std::int64_t seq = 0;
    std::uint64_t sent = 0;
    ros::WallRate period(rate);
    ROS_INFO("fuzz_node: %d buffers per channel every %.3f s on %s", 6, 1.0 / rate,
             transport.effectiveUrl().c_str());
    while (ros::ok()) {
      for (dtpp::TeamChannel c : dtpp::kAllTeamChannels) {
        const dtpp::AgentId member = sc.agents[robot(rng)].id;
        std::vector<std::vector<std::uint8_t>> out;
        out.push_back(dtpp::randomBytes(rng, static_cast<std::size_t>(max_bytes)));
        auto w = dtpp::randomValidBuffer(c, wrong, member, seq, rng);
        out.push_back(dtpp::mutateBytes(w, rng));
        out.push_back(std::move(w));
        auto o = dtpp::randomValidBuffer(c, cfg, cfg.self_id, seq, rng);
        out.push_back(dtpp::mutateBytes(o, rng));
        out.push_back(std::move(o));
        out.push_back(dtpp::randomValidBuffer(c, foreign, member, seq, rng));
        for (const auto& b : out) {
          transport.publishRaw(c, b.data(), b.size());
          ++sent;
        }
      }
      ++seq;
      transport.poll(std::chrono::milliseconds(0));
      period.sleep();
    }
    ROS_INFO("fuzz_node: %llu buffers sent", static_cast<unsigned long long>(sent));
  } catch (const dtpp::InputError& e) {
    ROS_FATAL("%s", e.what());
    return 2;
  } catch (const std::exception& e) {
    ROS_FATAL("fuzz_node: %s", e.what());
    return 1;
  }
  return 0;
}
