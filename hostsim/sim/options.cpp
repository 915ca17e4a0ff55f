#include "sim/options.h"

#include <cstdint>
#include <string_view>

#include "hostio/command_line.h"

namespace stiffis::hostsim {
namespace {

bool to_double(std::string_view text, double& out) {
  const auto v = hostio::to_finite_double(text);
  if (v) out = *v;
  return v.has_value();
}

bool to_u64(std::string_view text, std::uint64_t& out) {
  const auto v = hostio::to_unsigned(text, UINT64_MAX);
  if (v) out = *v;
  return v.has_value();
}

bool to_u32(std::string_view text, std::uint32_t& out) {
  const auto v = hostio::to_unsigned(text, UINT32_MAX);
  if (v) out = static_cast<std::uint32_t>(*v);
  return v.has_value();
}

bool to_vector3(std::string_view text, std::array<double, 3>& out) {
  std::size_t start = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::size_t comma = text.find(',', start);
    if ((i < 2) != (comma != std::string_view::npos)) return false;
    const std::string_view cell = text.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    if (!to_double(cell, out[i])) return false;
    start = comma + 1;
  }
  return true;
}

bool parse_trajectory(std::string_view text, std::vector<TrajectorySpec>& out, std::string& error) {
  out.clear();
  std::string_view rest(text);
  while (!rest.empty()) {
    const auto comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    TrajectorySpec spec;
    if (item == "postures") {
      spec.kind = TrajectoryKind::kPostures;
    } else if (item == "polish") {
      spec.kind = TrajectoryKind::kPolish;
    } else if (item == "sweep") {
      spec.kind = TrajectoryKind::kJointSweep;
    } else if (item == "random") {
      spec.kind = TrajectoryKind::kRandom;
    } else if (item.substr(0, 4) == "csv:" && item.size() > 4) {
      spec.kind = TrajectoryKind::kCsv;
      spec.csv_path = std::string(item.substr(4));
    } else {
      error = "--trajectory: unknown '" + std::string(item) +
              "' (postures, polish, sweep, random, csv:FILE; comma-separated to chain)";
      return false;
    }
    out.push_back(spec);
  }
  if (out.empty()) {
    error = "--trajectory: empty";
    return false;
  }
  return true;
}

}  // namespace

const char* usage_text() {
  return R"(usage: stiffis-hostsim --config FILE [OPTIONS]

Plays the robot on a CAN interface: sends JOINTS_12/34/56 per sample (sequence counter +1 per
sample), LOAD/PROCESS when given (on change and every --latched-every samples), listens to
RESULT/STATUS/INDICES (and ADVICE when the config's advice.enabled is true), computes the same
pipeline in-process from the firmware's config and checks every answer exactly after
quantization. Exit 0 only with no mismatch and no loss
beyond --max-loss (1 on failure, 2 on bad usage or set-up).

  --config FILE            the firmware's config (IDs, robot, rules, bindings, defaults,
                           advice.*: the ADVICE check follows the firmware's own keys)
  --interface NAME         CAN interface (default: the config's can_interface)
  --rate HZ                joint samples per second (default 500)
  --trajectory LIST        comma-separated, played in order (default postures):
                             postures  the study's five postures, each held --hold seconds
                             polish    raster (+-100 mm x, +-50 mm y) on a horizontal plane at
                                       posture 3's flange height, 150 mm toward the base,
                                       orientation held (DLS inverse kinematics)
                             sweep     joint-space sweep about posture 3
                             random    uniform in +-random-limit-deg per joint
                           polish, sweep and random last --segment-seconds each
                             csv:FILE  header q1..q6 (deg) [,fx_n,fy_n,fz_n,damping]
  --hold S                 seconds per posture (default 1)
  --segment-seconds S      length of polish/sweep/random (default 4)
  --samples N              total samples: trims or repeats the trajectory to exactly N
  --seed N                 random seed (default 1)
  --random-limit-deg D     random posture range (default 360)
  --load FX,FY,FZ          send LOAD (N, base frame; default: none, firmware default applies)
  --damping X              send PROCESS (damping ratio; default: none)
  --latched-every N        resend LOAD/PROCESS every N samples (default 100)
  --faults SPEC            inject faults, e.g. drop=5,crc=5,duplicate=5,reorder=5,truncate=5,
                           gap=5,burst=2,stall=2,foreign=2 (see the summary's expect_* keys)
  --burst-length N         samples per burst (default 16)
  --stall-ms N             pause per stall (default 50; keep it above the stale timeout)
  --noise N                N undecodable frames (random DLC/data, JOINTS or foreign IDs)
                           half a period after every sample (default 0)
  --csv FILE               per-sample CSV (sent, expected, received, latency)
  --plot FILE.svg          stability and stiffness over time
  --table                  per-segment table (posture, stiffness, deformation, stability, class)
  --replay FILE            send the input frames of a candump -l log, paced by its
                           timestamps (silences over 200 ms shortened), and check answers
  --record FILE            write every frame seen on the interface as a candump -l log
  --drain-ms N             longest wait for the last answers (default 3000; ends early
                           once every sample complete on the bus is answered)
  --max-loss N             lost answers tolerated (default 0)
  --wait-firmware-ms N     wait for the firmware's first STATUS before sending (default 3000)
  --allow-mismatch         report mismatches but exit 0
  --no-progress            no progress line on stderr

The last stdout line is machine-readable: "hostsim-summary key=value ...".
)";
}

// Every option of usage_text(), spelled as there. A repeated option takes its last value, as
// it always has (scripts append to a command line).
constexpr hostio::OptionSpec kOptions[] = {
    {"config", "FILE", true},
    {"interface", "NAME", true},
    {"rate", "HZ", true},
    {"trajectory", "LIST", true},
    {"hold", "S", true},
    {"segment-seconds", "S", true},
    {"samples", "N", true},
    {"seed", "N", true},
    {"random-limit-deg", "D", true},
    {"load", "FX,FY,FZ", true},
    {"damping", "X", true},
    {"latched-every", "N", true},
    {"faults", "SPEC", true},
    {"burst-length", "N", true},
    {"stall-ms", "N", true},
    {"noise", "N", true},
    {"csv", "FILE", true},
    {"plot", "FILE.svg", true},
    {"replay", "FILE", true},
    {"record", "FILE", true},
    {"drain-ms", "N", true},
    {"max-loss", "N", true},
    {"wait-firmware-ms", "N", true},
    {"table", "", true},
    {"allow-mismatch", "", true},
    {"no-progress", "", true},
};

std::optional<Options> parse_options(int argc, char** argv, std::string& error, bool& help) {
  const hostio::CommandLine line = hostio::parse_command_line(kOptions, argc, argv);
  help = line.help;
  if (help) return std::nullopt;
  if (!line.ok()) {
    error = line.error + " (see --help)";
    return std::nullopt;
  }
  Options o;
  for (const hostio::Argument& a : line.arguments) {
    if (a.option == nullptr) {
      error = "unexpected argument '" + a.value + "' (see --help)";
      return std::nullopt;
    }
    const std::string flag = "--" + std::string(a.option->name);
    const std::string_view v = a.value;
    const auto bad = [&](const char* what) {
      error = flag + ": " + what + ", got '" + a.value + "'";
      return std::nullopt;
    };
    double d = 0;
    std::uint64_t u = 0;
    std::uint32_t u32 = 0;
    if (a.is("no-progress")) {
      o.progress = false;
    } else if (a.is("table")) {
      o.table = true;
    } else if (a.is("allow-mismatch")) {
      o.allow_mismatch = true;
    } else if (a.is("config")) {
      o.config_path = a.value;
    } else if (a.is("interface")) {
      o.interface = a.value;
    } else if (a.is("rate")) {
      if (!to_double(v, d) || d <= 0.0 || d > 20000.0)
        return bad("expected a rate in (0, 20000] Hz");
      o.rate_hz = d;
    } else if (a.is("trajectory")) {
      if (!parse_trajectory(v, o.trajectory, error)) return std::nullopt;
    } else if (a.is("hold")) {
      if (!to_double(v, d) || d <= 0.0) return bad("expected seconds > 0");
      o.hold_s = d;
    } else if (a.is("segment-seconds")) {
      if (!to_double(v, d) || d <= 0.0) return bad("expected seconds > 0");
      o.segment_s = d;
    } else if (a.is("samples")) {
      if (!to_u64(v, u) || u == 0) return bad("expected a count > 0");
      o.samples = u;
    } else if (a.is("seed")) {
      if (!to_u64(v, u)) return bad("expected a non-negative integer");
      o.seed = u;
    } else if (a.is("random-limit-deg")) {
      if (!to_double(v, d) || d <= 0.0 || d > 360.0) return bad("expected degrees in (0, 360]");
      o.random_limit_deg = d;
    } else if (a.is("load")) {
      std::array<double, 3> f{};
      if (!to_vector3(v, f)) return bad("expected FX,FY,FZ in N");
      o.load_n = f;
    } else if (a.is("damping")) {
      if (!to_double(v, d) || d < 0.0) return bad("expected a damping ratio >= 0");
      o.damping = d;
    } else if (a.is("latched-every")) {
      if (!to_u32(v, u32) || u32 == 0) return bad("expected a count > 0");
      o.latched_every = u32;
    } else if (a.is("faults")) {
      if (!o.faults.parse(v, error)) return std::nullopt;
    } else if (a.is("burst-length")) {
      if (!to_u32(v, u32) || u32 < 2 || u32 > 255) return bad("expected 2..255 samples");
      o.faults.burst_length = u32;
    } else if (a.is("stall-ms")) {
      if (!to_u32(v, u32) || u32 == 0) return bad("expected ms > 0");
      o.faults.stall_ms = u32;
    } else if (a.is("noise")) {
      if (!to_u32(v, u32) || u32 > 64) return bad("expected 0..64 frames per sample");
      o.faults.noise_per_sample = u32;
    } else if (a.is("csv")) {
      o.csv_out = a.value;
    } else if (a.is("plot")) {
      o.plot_out = a.value;
    } else if (a.is("replay")) {
      o.replay_path = a.value;
    } else if (a.is("record")) {
      o.record_path = a.value;
    } else if (a.is("drain-ms")) {
      if (!to_u32(v, u32)) return bad("expected ms");
      o.drain_ms = u32;
    } else if (a.is("max-loss")) {
      if (!to_u64(v, u)) return bad("expected a count");
      o.max_loss = u;
    } else if (a.is("wait-firmware-ms")) {
      if (!to_u32(v, u32)) return bad("expected ms");
      o.start_wait_ms = u32;
    }
  }
  if (o.config_path.empty()) {
    error = "--config FILE is required (the firmware's config, e.g. firmware/stiffis.conf)";
    return std::nullopt;
  }
  return o;
}

}  // namespace stiffis::hostsim
