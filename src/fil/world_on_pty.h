// The whole hardware path with no hardware: the simulated robot in a
// simulated arena, its motors driven by the real firmware under simavr, and
// the firmware's USART on a pseudo-terminal where an outside host (`robocop
// run`) drives it; the robot's camera is served as MJPEG over HTTP
// (io::MjpegServer) for that host's cv::VideoCapture.
//
// The simulation (sim::Simulation) runs as `robocop sim --firmware` runs
// it, except that its own controller is passive (commands arrive over the
// pty, not from it) and its firmware is a PacedFirmware: every physics tick
// the LDR readings of the robot's pose feed the firmware's ADC, the AVR runs
// to the tick's time in wall-clock time, and the PWM and trigger pins drive
// the body and the gun. Each rendered camera frame is JPEG-encoded and
// published when the tick that rendered it has been reached on the wall
// clock. The world's clock starts when the first camera client starts
// streaming (so the host's camera and link set-up costs no mission time),
// and the run ends when the simulation does (finished, time limit), after
// `seconds` of simulated time, or when stop() says so. The result is the
// simulation's, scored as `robocop sim` scores it.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fil/paced_firmware.h"
#include "io/mjpeg_server.h"
#include "sim/simulation.h"

namespace robocop::fil {

struct WorldOnPtyOptions {
  int camera_port = 0;         // 0: any free port
  double seconds = 0.0;        // 0: until the simulation ends
  // JPEG quality of the served frames: 100 keeps the stream's own artifacts
  // out of the comparison with `robocop sim` (measured on seeds 1..9, mission
  // stepped per frame: total mission time 1237 s at 100, 1390 s at 95, 1534 s
  // at 90, 1336 s with the raw frames; every criminal down in all of them).
  int jpeg_quality = 100;
  std::uint64_t noise_seed = 0;  // 0: the arena's seed + 1, as `robocop sim`
  double client_poll_s = 0.01;   // how often the wait for the first camera client looks at stop()
};

class WorldOnPty {
public:
  WorldOnPty(const sim::Arena& arena, const std::string& elf_path, WorldOnPtyOptions options = {});
  ~WorldOnPty();

  const std::string& pty_path() const { return firmware_.pty_path(); }
  std::string url() const { return server_.url(); }
  const sim::Simulation& simulation() const { return simulation_; }
  int shots_by_firmware() const { return firmware_.shots(); }

  // Blocks: waits for the first camera client, then runs (see above). Returns
  // false if stop() ended it before a client came.
  bool run(const std::function<bool()>& stop);
  sim::RunResult result() const;
  // The pacing's lag behind the wall clock at each physics tick [s].
  const std::vector<double>& lags_s() const { return lags_s_; }

private:
  sim::SimOptions sim_options(const sim::Arena& arena) const;

  WorldOnPtyOptions options_;
  PacedFirmware firmware_;
  io::MjpegServer server_;
  sim::Simulation simulation_;
  std::string end_reason_;
  std::vector<double> lags_s_;
};

}  // namespace robocop::fil
