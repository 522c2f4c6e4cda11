#pragma once
// A running program that we feed on its standard input: `ffmpeg` encoding raw frames into a
// video, `rsvg-convert` turning an SVG into a PNG.
//
// Videos are written by the ffmpeg program rather than OpenCV's videoio, whose ~240 shared
// libraries every start of `mmc` would load (docs/architecture.md, "Executables"); the program
// also gives H.264, which every player and browser shows. Input goes over a socket (a dead
// program is then an error, not a SIGPIPE); its messages go to an anonymous in-memory file,
// read when it fails.

#include <string>
#include <sys/types.h>
#include <vector>

namespace mmc::sim {

/// Which program, the Debian package that has it, and what it is needed for ("writing a video").
struct ProgramSpec {
  std::string name;
  std::string package;
  std::string purpose;
};

inline const ProgramSpec kFfmpeg{"ffmpeg", "ffmpeg", "writing a video"};
inline const ProgramSpec kRsvgConvert{"rsvg-convert", "librsvg2-bin", "drawing a PNG from an SVG"};

class PipedProgram {
 public:
  /// Starts `program arguments...` (found on PATH). Throws UserError naming `what` and the
  /// package to install when the program cannot be found or started.
  PipedProgram(ProgramSpec program, std::vector<std::string> arguments, std::string what);
  /// Finishes (see finish()) when not finished; an error then is printed, not thrown.
  ~PipedProgram();
  PipedProgram(const PipedProgram&) = delete;
  PipedProgram& operator=(const PipedProgram&) = delete;

  /// Sends `size` bytes. Throws UserError with the program's message when it has quit.
  void write(const void* data, std::size_t size);
  /// Ends the input and waits for the program to finish. Throws UserError with its message when
  /// it did not exit with 0. Does nothing a second time.
  void finish();

 private:
  int wait_for_exit();  // ends the input; the program's wait status
  [[noreturn]] void fail(const std::string& why);

  ProgramSpec program_;
  std::string what_;
  pid_t pid_ = -1;
  int input_ = -1;     // our end of the socket that is the program's standard input
  int messages_ = -1;  // the memfd that is the program's standard error
};

}  // namespace mmc::sim
