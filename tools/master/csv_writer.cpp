#include "tools/master/csv_writer.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>

#include "common/error.hpp"
#include "common/path_text.hpp"

namespace flexarm::master {

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) {
    return text;
  }
  std::string quoted = "\"";
  for (const char c : text) {
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  }
  return quoted + "\"";
}

CsvWriter::CsvWriter(std::filesystem::path file, const std::vector<std::string>& columns,
                     std::chrono::milliseconds flushInterval)
    : file_(std::move(file)), columns_(columns.size()), flushInterval_(flushInterval) {
  stream_.reset(openFile(file_, "wb"));
  if (!stream_) {
    throw Error(ErrorCode::Io, "cannot write the output file '" + file_.string() +
                                   "': " + std::strerror(errno));
  }
  block_.resize(kBlockBytes + kRowSlack);
  appendText("time");
  for (const std::string& column : columns) {
    appendText(",");
    appendText(csvField(column));
  }
  appendText("\n");
  flush();  // the header at once: a reader can see the file's columns while the run goes on
}

CsvWriter::~CsvWriter() {
  try {
    flush();
  } catch (...) {
    // Destruction during unwinding: the error that unwinds matters more than this one.
  }
}

void CsvWriter::makeRoom(std::size_t bytes) {
  if (block_.size() - used_ < bytes) {
    flush();
  }
}

void CsvWriter::appendNumber(double value) {
  makeRoom(kRowSlack);
  used_ = static_cast<std::size_t>(std::to_chars(block_.data() + used_, block_.data() + block_.size(), value).ptr -
                                   block_.data());
}

void CsvWriter::appendText(const std::string& text) {
  makeRoom(text.size());
  if (text.size() > block_.size()) {  // longer than a whole block: straight to the file
    if (std::fwrite(text.data(), 1, text.size(), stream_.get()) != text.size()) {
      throw Error(ErrorCode::Io, "error while writing '" + file_.string() + "': " + std::strerror(errno));
    }
    return;
  }
  std::memcpy(block_.data() + used_, text.data(), text.size());
  used_ += text.size();
}

void CsvWriter::writeRow(double time, const std::vector<Value>& values) {
  if (values.size() != columns_) {
    throw Error(ErrorCode::InvalidArgument, "CSV row with " + std::to_string(values.size()) +
                                                " values for " + std::to_string(columns_) +
                                                " columns");
  }
  appendNumber(time);
  for (const Value& value : values) {
    makeRoom(kRowSlack);
    block_[used_++] = ',';
    if (const double* real = std::get_if<double>(&value)) {
      appendNumber(*real);
    } else if (const int* integer = std::get_if<int>(&value)) {
      used_ = static_cast<std::size_t>(
          std::to_chars(block_.data() + used_, block_.data() + block_.size(), *integer).ptr - block_.data());
    } else if (const bool* flag = std::get_if<bool>(&value)) {
      block_[used_++] = *flag ? '1' : '0';
    } else {
      appendText(csvField(std::get<std::string>(value)));
    }
  }
  makeRoom(1);
  block_[used_++] = '\n';
  ++rows_;
  if (used_ >= kBlockBytes || std::chrono::steady_clock::now() - lastWrite_ >= flushInterval_) {
    flush();
  }
}

void CsvWriter::flush() {
  lastWrite_ = std::chrono::steady_clock::now();
  if (used_ == 0) {
    return;
  }
  const std::size_t written = std::fwrite(block_.data(), 1, used_, stream_.get());
  const bool failed = written != used_ || std::fflush(stream_.get()) != 0;
  used_ = 0;
  if (failed) {
    throw Error(ErrorCode::Io, "error while writing '" + file_.string() + "': " + std::strerror(errno));
  }
}

}  // namespace flexarm::master
