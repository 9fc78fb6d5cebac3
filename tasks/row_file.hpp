#pragma once
// An output table that grows by rows (series.csv, probe_N.csv) and never
// shows a reader a partial row (issue 17): rows are formatted into a buffer
// of our own and handed to write(2) only whole, so a kill -9 or a crash
// leaves the file ending on '\n'. stdio would flush its buffer wherever it
// fills, mid-row. (A kill -9 can still cut the one row that spans a page
// boundary while the kernel copies it: see write_rows.)
#include <cstdint>
#include <filesystem>
#include <string>

namespace gfem {

class RowFile {
 public:
  // A new file holding `header` (a whole line), or, with resume_at set and
  // the file at least that long, the file cut back to resume_at and
  // appended to. Throws std::runtime_error naming the file.
  RowFile(const std::filesystem::path& path, const std::string& header, const std::uint64_t* resume_at = nullptr);
  ~RowFile();  // writes what is buffered; an error then is dropped (call flush() to see it)
  RowFile(const RowFile&) = delete;
  RowFile& operator=(const RowFile&) = delete;

  // The row being built; end_row() when it is whole.
  std::string& row() { return pending_; }
  // Marks the end of a row: it is written with the next flush, at the
  // latest when the buffer holds kFlushBytes.
  void end_row();
  // Writes every whole row; throws std::runtime_error naming the file.
  void flush();
  // Bytes the file holds once its whole rows are written: what it holds
  // after a flush, and what a row kept in memory (tasks/last_good_state.hpp)
  // ends at before one.
  std::uint64_t bytes_written() const { return bytes_ + whole_; }

  static constexpr std::size_t kFlushBytes = 1 << 13;  // about what stdio buffered

 private:
  void write_rows(const char* rows, std::size_t size);
  void write_all(const char* data, std::size_t size);

  std::filesystem::path path_;
  int fd_ = -1;
  std::string pending_;       // whole rows, then the row being built
  std::size_t whole_ = 0;     // bytes of pending_ that are whole rows
  std::uint64_t bytes_ = 0;   // in the file
};

}  // namespace gfem
