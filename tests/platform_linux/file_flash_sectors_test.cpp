// twip-fw's parameter store in a file: NOR semantics, written through, read back by a new
// instance (a restart), and the parameter store on top of it.
#include <doctest/doctest.h>

#include <stdlib.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "firmware/config/param_store.hpp"
#include "platform/linux/file_flash_sectors.hpp"

using twip::platform::FileFlashSectors;

namespace {

std::string scratch() {
  std::string t = "/tmp/twip_flash_file_XXXXXX";
  REQUIRE(mkdtemp(t.data()) != nullptr);
  return t;
}

}  // namespace

TEST_CASE("GIVEN no file WHEN opened THEN erased; WHEN written and opened again THEN the words are back") {
  const std::string dir = scratch();
  const std::string path = dir + "/robot.params";
  {
    FileFlashSectors f(path);
    CHECK(f.read(0, 0) == 0xFFFFFFFFu);
    CHECK(f.read(1, FileFlashSectors::kSectorWords - 1) == 0xFFFFFFFFu);
    CHECK_FALSE(std::filesystem::exists(path));  // nothing written yet
    REQUIRE(f.program(1, 7, 0x12345678u));
    // programming only clears bits, as NOR flash does
    REQUIRE(f.program(1, 7, 0xFFFF0000u));
    CHECK(f.read(1, 7) == 0x12340000u);
    CHECK(std::filesystem::file_size(path) == size_t{FileFlashSectors::kSectors} * FileFlashSectors::kSectorWords * 4);
  }
  FileFlashSectors again(path);
  CHECK(again.read(1, 7) == 0x12340000u);
  CHECK(again.read(0, 7) == 0xFFFFFFFFu);
  REQUIRE(again.erase(1));
  CHECK(FileFlashSectors(path).read(1, 7) == 0xFFFFFFFFu);
  // AND out-of-range addresses fail instead of writing elsewhere
  CHECK_FALSE(again.program(2, 0, 0));
  CHECK_FALSE(again.program(0, FileFlashSectors::kSectorWords, 0));
  std::filesystem::remove_all(dir);
}

TEST_CASE("GIVEN the parameter store on a file WHEN saved THEN a new instance loads the copy") {
  const std::string dir = scratch();
  const std::string path = dir + "/robot.params";
  const std::array<uint32_t, 3> words{1u, 2u, 0xDEADBEEFu};
  {
    FileFlashSectors f(path);
    twip::config::ParamStore store(f, twip::config::ParamStore::Params{});
    REQUIRE(store.save(words.data(), 3) == twip::config::SaveResult::kOk);
  }
  FileFlashSectors f(path);
  twip::config::ParamStore store(f, twip::config::ParamStore::Params{});
  std::array<uint32_t, 3> out{};
  const auto c = store.load(out.data(), 3);
  CHECK(c.source == twip::config::StoreSource::kSectorA);
  CHECK(out == words);
  std::filesystem::remove_all(dir);
}

TEST_CASE("GIVEN a file that is not a parameter file WHEN opened THEN one line names it and its size") {
  const std::string dir = scratch();
  const std::string path = dir + "/notes.txt";
  std::ofstream(path) << "hello";
  CHECK_THROWS_WITH_AS(FileFlashSectors{path}, (path + ": 5 bytes, not a parameter file of 8192 bytes").c_str(),
                       std::runtime_error);
  std::filesystem::remove_all(dir);
}
