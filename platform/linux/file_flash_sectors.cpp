#include "platform/linux/file_flash_sectors.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace twip::platform {

namespace {
constexpr size_t kFileBytes = size_t{FileFlashSectors::kSectors} * FileFlashSectors::kSectorWords * 4u;
}

FileFlashSectors::FileFlashSectors(std::string path)
    : path_(std::move(path)), mem_(size_t{kSectors} * kSectorWords, ~0u) {
  std::ifstream in(path_, std::ios::binary);
  if (!in.is_open()) {
    if (errno == ENOENT) return;  // a new store: erased
    throw std::runtime_error(path_ + ": cannot open the parameter file (" + std::strerror(errno) + ")");
  }
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() != kFileBytes)
    throw std::runtime_error(path_ + ": " + std::to_string(bytes.size()) + " bytes, not a parameter file of " +
                             std::to_string(kFileBytes) + " bytes");
  for (size_t i = 0; i < mem_.size(); ++i) {
    uint32_t w = 0;
    for (size_t b = 0; b < 4; ++b) w |= static_cast<uint32_t>(static_cast<uint8_t>(bytes[4 * i + b])) << (8 * b);
    mem_[i] = w;
  }
}

bool FileFlashSectors::write_through(uint32_t first_word, uint32_t words) {
  const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    last_error_ = path_ + ": " + std::strerror(errno);
    return false;
  }
  bool ok = true;
  // A new file is written whole first, so that it always has the full size.
  struct stat st {};
  if (::fstat(fd, &st) == 0 && static_cast<size_t>(st.st_size) != kFileBytes) {
    first_word = 0;
    words = static_cast<uint32_t>(mem_.size());
  }
  std::vector<uint8_t> out(size_t{words} * 4u);
  for (uint32_t i = 0; i < words; ++i)
    for (uint32_t b = 0; b < 4; ++b) out[4 * i + b] = static_cast<uint8_t>(mem_[first_word + i] >> (8 * b));
  const ssize_t n = ::pwrite(fd, out.data(), out.size(), static_cast<off_t>(first_word) * 4);
  if (n != static_cast<ssize_t>(out.size())) {
    last_error_ = path_ + ": write failed (" + (n < 0 ? std::strerror(errno) : "short write") + ")";
    ok = false;
  }
  ::close(fd);
  return ok;
}

bool FileFlashSectors::erase(uint32_t sector) {
  if (sector >= kSectors) return false;
  for (uint32_t i = 0; i < kSectorWords; ++i) mem_[size_t{sector} * kSectorWords + i] = ~0u;
  return write_through(sector * kSectorWords, kSectorWords);
}

bool FileFlashSectors::program(uint32_t sector, uint32_t index, uint32_t word) {
  if (sector >= kSectors || index >= kSectorWords) return false;
  const uint32_t at = sector * kSectorWords + index;
  mem_[at] &= word;
  return write_through(at, 1);
}

uint32_t FileFlashSectors::read(uint32_t sector, uint32_t index) const {
  if (sector >= kSectors || index >= kSectorWords) return ~0u;
  return mem_[size_t{sector} * kSectorWords + index];
}

}  // namespace twip::platform
