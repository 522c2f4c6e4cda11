#include "tools/lab/lcm_log/recorder.hpp"

#include "core/error.hpp"

namespace mmc::lcm_log {

LogRecorder::LogRecorder(lcm::LCM& lcm, const std::filesystem::path& path, ChannelFilter channels,
                         EventLogWriter::Mode mode)
    : writer_(path, mode),
      filter_(std::move(channels)),
      subscription_(lcm, ".*", [this](const std::string& channel, const lcm_recv_buf_t& buffer) {
        if (error_ || !filter_.accepts(channel)) return;
        try {  // never let an exception unwind through LCM's C dispatch
          writer_.write(buffer.recv_utime, channel, buffer.data, buffer.data_size);
          writer_.flush();  // a recorder killed without warning loses nothing it received
          channels_.insert(channel);
        } catch (const UserError& e) {
          error_ = e.what();
        }
      }) {}

}  // namespace mmc::lcm_log
