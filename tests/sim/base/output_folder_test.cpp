#include "sim/base/output_folder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <string_view>

#include "sim/base/file_io.h"
#include "tests/sim/base/folder_test.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;

class OutputFolder : public testing::FolderTest {
 protected:
  static bool Ours(std::string_view name) { return name.starts_with("frame_"); }
  void Touch(const std::string& name) const { ASSERT_TRUE(write_file(Path(name), name).ok()); }
};

TEST_F(OutputFolder, ListsTheFirstNamesAndSaysWhenThereAreMore) {
  EXPECT_EQ(entry_list({}, 3), "");
  EXPECT_EQ(entry_list({"a", "b", "c"}, 3), "a, b, c");
  EXPECT_EQ(entry_list({"a", "b", "c", "d"}, 3), "a, b, c, ...");
}

TEST_F(OutputFolder, AnEmptyOrMissingFolderIsFine) {
  EXPECT_TRUE(prepare_output_folder(dir_.string(), false, Ours, "why").ok());
  EXPECT_TRUE(prepare_output_folder(Path("missing"), false, Ours, "why").ok());
  EXPECT_FALSE(fs::exists(Path("missing")));
}

TEST_F(OutputFolder, AFolderThatHoldsAnythingIsRefusedWithWhatItHolds) {
  Touch("notes.txt");
  Touch("frame_00000.png");
  Status s = prepare_output_folder(dir_.string(), false, Ours, "they would mix");
  EXPECT_EQ(s.kind(), StatusKind::kInvalidArgument);
  EXPECT_EQ(s.message(),
            dir_.string() + " is not empty (frame_00000.png, notes.txt): they would mix");
  Touch("frame_00001.png");
  Touch("frame_00002.png");
  s = prepare_output_folder(dir_.string(), false, Ours, "they would mix");
  EXPECT_EQ(s.message(), dir_.string() +
                             " is not empty (frame_00000.png, frame_00001.png, frame_00002.png, "
                             "... (4 in all)): they would mix");
  EXPECT_EQ(EntryCount(), 4u);  // a refusal removes nothing
}

TEST_F(OutputFolder, OverwritingRemovesOnlyOurEntries) {
  Touch("notes.txt");
  Touch("frame_00000.png");
  fs::create_directories(dir_ / "frame_dir" / "deep");
  ASSERT_TRUE(prepare_output_folder(dir_.string(), true, Ours, "why").ok());
  EXPECT_EQ(EntryCount(), 1u);
  EXPECT_EQ(Slurp(Path("notes.txt")), "notes.txt");
}

}  // namespace
}  // namespace loopscope
