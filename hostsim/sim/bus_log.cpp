#include "sim/bus_log.h"

#include <cerrno>
#include <cstring>
#include <fstream>

namespace stiffis::hostsim {

bool read_candump_log(const std::string& path, std::vector<transport::CandumpRecord>& out,
                      std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot open: " + std::strerror(errno);
    return false;
  }
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    transport::CandumpRecord record;
    const auto status = transport::parse_candump_line(line, record);
    if (status == transport::CandumpParse::kEmpty) continue;
    if (status != transport::CandumpParse::kOk) {
      error = path + ":" + std::to_string(number) + ": " + transport::to_string(status);
      return false;
    }
    out.push_back(record);
  }
  if (out.empty()) {
    error = path + ": no frames";
    return false;
  }
  return true;
}

bool CandumpWriter::open(const std::string& path, std::string& error) {
  file_.discard();
  lines_ = 0;
  path_ = path;
  if (!file_.open(path, error)) {
    error = path + ": cannot write: " + error;
    return false;
  }
  return true;
}

void CandumpWriter::write(std::int64_t time_us, const char* interface,
                          const canproto::Frame& frame) {
  std::FILE* out = file_.stream();
  if (out == nullptr) return;
  transport::CandumpRecord record;
  record.time_us = time_us;
  std::strncpy(record.interface.data(), interface, record.interface.size() - 1);
  record.frame = frame;
  char line[transport::kMaxCandumpLine + 1];
  if (transport::format_candump_line(record, line) > 0) {
    std::fputs(line, out);
    std::fputc('\n', out);
    ++lines_;
  }
}

bool CandumpWriter::close(std::string& error) {
  if (!file_.commit(error)) {
    error = path_ + ": cannot write: " + error;
    return false;
  }
  return true;
}

}  // namespace stiffis::hostsim
