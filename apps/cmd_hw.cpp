// wsan hw navigate — the potential-field navigation on the hardware stack (a Pioneer over ARCOS, Cricket
// listeners on serial ports), logging the data of the seed's Fig. 6.5–6.6 and stopping the robot safely
// on every exit path (normal end, error, timeout, SIGINT/SIGTERM);
// wsan hw emulate — the Pioneer emulator (TCP and a pseudo-terminal) and one Cricket listener emulator
// per lab listener (pseudo-terminals), so the lab can be rehearsed on a laptop.
#include <atomic>
#include <cmath>
#include <filesystem>
#include <csignal>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include "cli_common.hpp"
#include "commands.hpp"
#include "wsan/detail/atomic_file.hpp"
#include "wsan_hw/cricket_emulator.hpp"
#include "wsan_hw/cricket_port.hpp"
#include "wsan_hw/lab.hpp"
#include "wsan_hw/navigation.hpp"
#include "wsan_hw/pioneer.hpp"
#include "wsan_hw/transport.hpp"

namespace wsan::cli {

namespace {
std::atomic<bool> hw_cancel{false};
extern "C" void on_hw_signal(int) { hw_cancel = true; }

struct signal_scope {  // installs the cancel handler for SIGINT and SIGTERM, restores on exit
  void (*old_int)(int), (*old_term)(int);
  signal_scope() : old_int(std::signal(SIGINT, on_hw_signal)), old_term(std::signal(SIGTERM, on_hw_signal)) { hw_cancel = false; }
  ~signal_scope() { std::signal(SIGINT, old_int), std::signal(SIGTERM, old_term); }
};

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  return out;
}

void write_logs(const std::string& dir, const hw::hw_navigation_result& r, std::size_t listeners) {
  std::filesystem::create_directories(dir);
  detail::write_file_atomically(dir + "/trajectory.csv", [&](std::ostream& o) {
    o << "step,phase,x_mm,y_mm,heading_deg\n";
    for (const auto& s : r.log) o << s.step << ',' << s.phase << ',' << s.x_mm << ',' << s.y_mm << ',' << s.heading_rad * 180 / 3.14159265358979323846 << '\n';
  });
  detail::write_file_atomically(dir + "/potentials.csv", [&](std::ostream& o) {
    o << "step,phase,chosen";
    for (std::size_t i = 0; i < listeners; ++i) o << ",listener" << i;
    o << '\n';
    for (const auto& s : r.log) {
      o << s.step << ',' << s.phase << ',' << s.chosen;
      for (double p : s.potential) o << ',' << p;
      o << '\n';
    }
  });
  detail::write_file_atomically(dir + "/minima.csv", [&](std::ostream& o) {
    o << "phase,x_mm,y_mm,A,B,C\n";
    for (std::size_t i = 0; i < r.minima.size(); ++i) {
      const auto& t = r.plan.at(i);
      auto id = [](node_id v) { return v == no_node ? std::string("none") : std::to_string(v); };
      o << i + 1 << ',' << r.minima[i].first << ',' << r.minima[i].second << ',' << id(t.a) << ',' << id(t.b) << ',' << id(t.c) << '\n';
    }
  });
}
}  // namespace

int run_hw_navigate(const hw_navigate_args& a) {
  const hw::lab L = hw::load_lab(a.lab);
  const auto specs = split_list(a.listeners);
  if (specs.size() != L.listeners.size())
    throw usage_error("--listeners: " + std::to_string(specs.size()) + " ports given, the lab has " + std::to_string(L.listeners.size()) + " listeners");
  // Everything that can be refused is refused before the robot moves.
  const double step = a.step > 0 ? a.step : L.step;
  if (!std::isfinite(a.step) || a.step < 0 || !(step > 0) || step > 2.0)
    throw usage_error("--step: " + std::to_string(a.step) + " m is not a step length in (0, 2] m (the seed's is 0.15 m; MOVE takes at most 32 767 mm)");
  if (a.samples < 1 || a.samples > 1000) throw usage_error("--samples: expected 1..1000 readings per listener and beacon");
  try {  // the endpoints' syntax, port and baud rate: a usage error, before anything is opened
    (void)hw::parse_endpoint(a.robot, 9600);
    for (const auto& s : specs) (void)hw::parse_endpoint(s, 115200);
  } catch (const hw::io_error& e) {
    throw usage_error(std::string(e.what()));
  }
  if (!a.log.empty()) {
    std::error_code ec;
    if (std::filesystem::exists(a.log, ec) && !std::filesystem::is_directory(a.log, ec))
      throw usage_error("--log: " + a.log + " exists and is not a directory");
    std::filesystem::create_directories(a.log, ec);
    if (ec) throw usage_error("--log: cannot create the directory " + a.log + ": " + ec.message());
  }
  signal_scope signals;
  auto robot_port = hw::open_endpoint(a.robot, 9600, 5000);
  std::vector<std::unique_ptr<hw::fd_transport>> ports;
  for (const auto& s : specs) ports.push_back(hw::open_endpoint(s, 115200, 2000));
  hw::pioneer_client_options po;
  po.cancel = &hw_cancel;
  hw::pioneer_client robot(*robot_port, po);
  std::vector<hw::transport*> raw;
  for (auto& p : ports) raw.push_back(p.get());
  hw::hw_navigation_options o;
  o.step_m = step;
  o.cancel = &hw_cancel;
  o.samples = a.samples;
  hw::hw_navigator nav(L, robot, raw, o);
  hw::hw_navigation_result r;
  int code = 0;
  bool handshake = false;
  // Every way out of the mission keeps what was measured: the navigator builds its result in place.
  auto failed = [&](const std::string& why, int c) {
    r = nav.result();
    r.reached = false;
    r.reason = why;
    code = c;
  };
  try {
    std::vector<std::string> versions;  // every listener answers before the robot moves
    for (auto& p : ports) {
      hw::cricket::line_parser parser;
      versions.push_back(hw::cricket_command(*p, parser, 'G', "VR"));
    }
    for (std::size_t i = 0; i < versions.size(); ++i) std::cout << "listener_" << i << "_version=" << versions[i] << "\n";
    const auto id = robot.connect();
    handshake = true;
    std::cerr << "wsan: hw: connected to " << id.name << " (" << id.cls << ", " << id.subclass << ") on " << robot_port->describe() << "\n";
    r = nav.run();
    code = r.reached ? 0 : 4;
  } catch (const hw::cancelled&) {
    failed("interrupted", 130);
  } catch (const hw::io_error& e) {
    failed(std::string("io_error: ") + e.what(), 1);
  } catch (const std::exception& e) {
    failed(std::string("error: ") + e.what(), 1);
  }
  const bool was_connected = robot.connected();
  robot.shutdown();  // STOP, ENABLE 0, CLOSE — once, on every path (the destructor would too)
  if (!a.log.empty()) write_logs(a.log, r, L.listeners.size());
  std::cout << "reached=" << (r.reached ? "true" : "false") << "\nreason=" << r.reason << "\nstart_node=" << r.start_node << "\nphases=" << r.phases
            << "\nsteps=" << r.steps << "\nplan=" << r.plan.size() << "\nlogged_steps=" << r.log.size() << "\nfinal_x_mm=" << robot.x_mm()
            << "\nfinal_y_mm=" << robot.y_mm() << "\nsips=" << robot.sips() << "\nlistener_lines=" << r.listener_stats.lines
            << "\nlistener_ranged=" << r.listener_stats.ranged << "\nlistener_garbage=" << r.listener_stats.garbage
            << "\nlistener_discarded_in_motion=" << r.discarded_readings << "\nrobot_bad_checksums=" << robot.stream_stats().bad_checksum
            << "\nhandshake=" << (handshake ? "done" : "not completed")
            << "\nshutdown=" << (was_connected ? "STOP,ENABLE 0,CLOSE" : "none (the connection was never open)") << "\n";
  if (!a.log.empty()) std::cout << "log=" << a.log << "\n";
  if (code == 1) std::cerr << "wsan: error: " << r.reason << "\n";
  return code;
}

int run_hw_emulate(const hw_emulate_args& a) {
  if (!(a.seconds >= 0 && a.seconds <= 1e7)) throw usage_error("--seconds: expected 0 (no limit) to 10 000 000");
  const hw::lab L = hw::load_lab(a.lab);
  signal_scope signals;
  hw::pioneer_emulator_options eo;
  eo.identity.subclass = L.subclass;
  eo.watchdog_ms = a.watchdog_ms >= 0 ? a.watchdog_ms : L.emulator.watchdog_ms;
  eo.max_speed_mm_s = L.emulator.speed_mm_s;
  eo.max_turn_deg_s = L.emulator.turn_deg_s;
  eo.trans_accel_mm_s2 = L.emulator.accel_mm_s2, eo.trans_decel_mm_s2 = L.emulator.decel_mm_s2;
  eo.rot_accel_deg_s2 = L.emulator.rot_accel_deg_s2, eo.rot_decel_deg_s2 = L.emulator.rot_decel_deg_s2;
  eo.x_mm = L.start_x * 1000, eo.y_mm = L.start_y * 1000, eo.heading_rad = L.start_heading_deg * hw::detail::deg;
  hw::pioneer_emulator robot(eo);
  hw::tcp_listener tcp(a.port);
  hw::pty robot_pty = hw::open_pty();
  std::vector<hw::pty> listener_ptys;
  for (std::size_t i = 0; i < L.listeners.size(); ++i) listener_ptys.push_back(hw::open_pty());
  std::cout << "robot_tcp=127.0.0.1:" << tcp.port() << "\nrobot_pty=" << robot_pty.slave_name << "\n";
  std::string all;
  for (std::size_t i = 0; i < listener_ptys.size(); ++i) {
    std::cout << "listener_" << i << "=" << listener_ptys[i].slave_name << "\n";
    all += (i ? "," : "") + std::string("serial:") + listener_ptys[i].slave_name;
  }
  std::cout << "listeners=" << all << "\n" << std::flush;
  std::vector<hw::cricket_emulator::report> lreports(L.listeners.size());
  // The listener threads are stopped and joined on every way out, exceptions included (a joinable
  // std::thread destroyed by an exception is std::terminate: "terminate called without an active exception").
  struct joiner {
    std::vector<std::thread> threads;
    ~joiner() {
      hw_cancel = true;
      for (auto& th : threads)
        if (th.joinable()) th.join();
    }
  } join;
  auto& threads = join.threads;
  for (std::size_t i = 0; i < L.listeners.size(); ++i)
    threads.emplace_back([&, i] {
      hw::cricket_emulator e(L, i, [&, i] { const auto p = robot.pose(); return hw::cricket_emulator::place(L, i, p.x_mm, p.y_mm, p.heading_rad); },
                             L.emulator.seed * 1000 + i);
      lreports[i] = e.run(*listener_ptys[i].master, hw_cancel);
    });
  const auto t0 = std::chrono::steady_clock::now();
  // --seconds bounds the whole run, sessions included (a client that never leaves cannot hold it).
  const auto deadline = a.seconds > 0 ? t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(a.seconds))
                                      : std::chrono::steady_clock::time_point::max();
  std::size_t sessions = 0, violations = 0;
  while (!hw_cancel && (a.seconds <= 0 || std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < a.seconds)) {
    std::unique_ptr<hw::fd_transport> client = tcp.accept(20);
    hw::arcos::bytes first;
    hw::transport* t = client.get();
    if (!t) {  // a client on the pseudo-terminal?
      std::uint8_t buf[256];
      const std::size_t n = robot_pty.master->read_some(buf, sizeof buf, 0);
      if (n == 0) continue;
      first.assign(buf, buf + n);
      t = robot_pty.master.get();
    }
    const auto rep = robot.serve(*t, hw_cancel, first, deadline);
    ++sessions;
    const auto pose = robot.pose();
    std::ostringstream received;
    for (const auto& [k, v] : rep.received) received << (received.tellp() > 0 ? "," : "") << k << ":" << v;
    std::cout << "session=" << sessions << "\nsynced=" << (rep.synced ? "true" : "false") << "\nopened=" << (rep.opened ? "true" : "false")
              << "\nclosed=" << (rep.closed ? "true" : "false") << "\nmotors_enabled_at_end=" << (rep.motors_enabled ? "true" : "false")
              << "\nwatchdog_stops=" << rep.watchdog_stops << "\nsips_sent=" << rep.sips_sent << "\nreceived=" << received.str()
              << "\nlast_commands=";
    std::string last;
    for (std::size_t k = rep.sequence.size() > 3 ? rep.sequence.size() - 3 : 0; k < rep.sequence.size(); ++k) last += (last.empty() ? "" : ",") + rep.sequence[k];
    std::cout << last << "\nfinal_x_mm=" << pose.x_mm << "\nfinal_y_mm=" << pose.y_mm << "\nended_by=" << rep.ended_by << "\nviolations=" << rep.violation_count << "\n";
    for (const auto& v : rep.violations) std::cout << "violation=" << v << "\n";
    std::cout << std::flush;
    if (rep.violation_count > rep.violations.size()) std::cout << "violation=... and " << rep.violation_count - rep.violations.size() << " more\n";
    violations += rep.violation_count;
    if (a.once) break;
  }
  hw_cancel = true;
  for (auto& th : threads) th.join();
  threads.clear();
  for (std::size_t i = 0; i < lreports.size(); ++i) {
    std::cout << "listener_" << i << "_lines=" << lreports[i].lines << "\nlistener_" << i << "_violations=" << lreports[i].violation_count << "\n";
    for (const auto& v : lreports[i].violations) std::cout << "violation=listener " << i << ": " << v << "\n";
    violations += lreports[i].violation_count;
  }
  std::cout << "sessions=" << sessions << "\ntotal_violations=" << violations << "\n";
  return violations ? 4 : 0;
}

}  // namespace wsan::cli

namespace wsan::cli {

void add_hw_command(CLI::App& app, command_list& out) {
  auto* hw = app.add_subcommand("hw", "The hardware testbed of Ch. 6: a Pioneer 3-DX over ARCOS and Cricket motes (or their emulators)");
  hw->require_subcommand(1);
  auto hna = std::make_shared<hw_navigate_args>();
  auto* hw_nav = hw->add_subcommand("navigate", "Potential-field navigation on the hardware stack; logs the trajectory, minima and potentials");
  hw_nav->add_option("--robot", hna->robot, "tcp:HOST:PORT or serial:DEVICE[@BAUD] (default 9600)")->required();
  hw_nav->add_option("--listeners", hna->listeners, "The listeners' ports in the lab file's order: serial:DEV[@BAUD],... (default 115200)")->required();
  hw_nav->add_option("--lab", hna->lab, "Lab file (JSON): beacons, listeners, target, step")->required();
  hw_nav->add_option("--step", hna->step, "Step length in metres (default: the lab's, 0.15)")->check(nonnegative);
  hw_nav->add_option("--samples", hna->samples, "Fresh ranged readings averaged per listener and beacon at each step")->capture_default_str()->check(CLI::Range(1, 100));
  hw_nav->add_option("--log", hna->log, "Directory for trajectory.csv, potentials.csv, minima.csv");
  auto hea = std::make_shared<hw_emulate_args>();
  auto* hw_emu = hw->add_subcommand("emulate", "Start the Pioneer emulator (TCP and a pseudo-terminal) and the Cricket listener emulators; ports printed");
  hw_emu->add_option("--lab", hea->lab, "Lab file (JSON)")->required();
  hw_emu->add_option("--port", hea->port, "TCP port (0: any free one; the standard simulator uses 8101)")->capture_default_str()->check(CLI::Range(0, 65535));
  hw_emu->add_option("--watchdog-ms", hea->watchdog_ms, "Stop the robot after this long without a command (default: the lab's, 2000)");
  hw_emu->add_flag("--once", hea->once, "Exit after the first client session");
  hw_emu->add_option("--seconds", hea->seconds, "Exit after this long (0: until SIGINT)")->capture_default_str()->check(nonnegative);
  out.push_back({hw_nav, [hna] {
    return run_hw_navigate(*hna);
  }});
  out.push_back({hw_emu, [hea] {
    return run_hw_emulate(*hea);
  }});
}

}  // namespace wsan::cli
