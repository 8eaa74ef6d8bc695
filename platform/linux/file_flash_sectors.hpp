#pragma once
// FileFlashSectors: the parameter store's flash (hal::FlashSectors) kept in a file, so that
// twip-fw's parameters survive a restart (--param-file). NOR semantics as on the board:
// erase sets a sector to all ones, programming ANDs a word in. The file is the sectors
// back to back, each word little-endian; a missing file starts erased (and is created at
// the first write). Every operation is written through to the file before it returns (no
// fsync: a killed process loses nothing, a host power cut is not what this models).
//
//   twip::platform::FileFlashSectors flash{"robot.params"};   // 2 sectors of 1024 words
//   twip::config::ParamServer server{flash, defaults};

#include <cstdint>
#include <string>
#include <vector>

#include "hal/flash_sectors.hpp"

namespace twip::platform {

class FileFlashSectors final : public hal::FlashSectors {
 public:
  static constexpr uint32_t kSectors = 2;
  static constexpr uint32_t kSectorWords = 1024;  // 4 KiB a sector: room for 1020 parameter words

  // Throws std::runtime_error with one line when the file exists but cannot be read or is
  // not kSectors x kSectorWords words long.
  explicit FileFlashSectors(std::string path);

  uint32_t sector_words() const override { return kSectorWords; }
  bool erase(uint32_t sector) override;
  bool program(uint32_t sector, uint32_t index, uint32_t word) override;
  uint32_t read(uint32_t sector, uint32_t index) const override;

  const std::string& path() const { return path_; }
  // The reason of the last failed write ("" when none failed).
  const std::string& last_error() const { return last_error_; }

 private:
  bool write_through(uint32_t first_word, uint32_t words);

  std::string path_;
  std::vector<uint32_t> mem_;
  std::string last_error_;
};

}  // namespace twip::platform
