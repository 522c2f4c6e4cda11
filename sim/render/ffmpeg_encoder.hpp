#pragma once
// A running `ffmpeg` program that encodes raw frames into a video file.
//
// Videos are written by the ffmpeg program rather than OpenCV's videoio, whose ~240 shared
// libraries every start of `mmc` would load (docs/architecture.md, "Executables"); the program
// also gives H.264, which every player and browser shows. Frames go to ffmpeg's standard input
// over a socket (a dead ffmpeg is then an error, not a SIGPIPE); its messages go to an
// anonymous in-memory file, read when it fails.

#include <string>
#include <sys/types.h>
#include <vector>

namespace mmc::sim {

class FfmpegEncoder {
 public:
  /// Starts `ffmpeg arguments...`, with "-i -" among them for the frames. Throws UserError
  /// naming `what` when the ffmpeg program cannot be found or started.
  FfmpegEncoder(std::vector<std::string> arguments, std::string what);
  /// Finishes (see finish()) when not finished; an error then is printed, not thrown.
  ~FfmpegEncoder();
  FfmpegEncoder(const FfmpegEncoder&) = delete;
  FfmpegEncoder& operator=(const FfmpegEncoder&) = delete;

  /// Sends `size` bytes of frame data. Throws UserError with ffmpeg's message when it has quit.
  void write(const void* data, std::size_t size);
  /// Ends the input and waits for ffmpeg to write the file. Throws UserError with ffmpeg's
  /// message when it did not exit with 0. Does nothing a second time.
  void finish();

 private:
  int wait_for_exit();  // ends the input; ffmpeg's wait status
  [[noreturn]] void fail(const std::string& why);

  std::string what_;
  pid_t pid_ = -1;
  int input_ = -1;     // our end of the socket that is ffmpeg's standard input
  int messages_ = -1;  // the memfd that is ffmpeg's standard error
};

}  // namespace mmc::sim
