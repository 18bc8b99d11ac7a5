#include "sim/base/file_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <zlib.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/sim/base/folder_test.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;

class FileIo : public testing::FolderTest {};

TEST_F(FileIo, ReadsAFileUpToTheLimit) {
  ASSERT_TRUE(write_file(Path("a"), std::string(1024, 'x')).ok());
  std::string text = "old";
  ASSERT_TRUE(read_file(Path("a"), 1024, "the file", &text).ok());
  EXPECT_EQ(text, std::string(1024, 'x'));
}

TEST_F(FileIo, RefusesALargerFileNamingItAndTheLimit) {
  ASSERT_TRUE(write_file(Path("a"), std::string(1025, 'x')).ok());
  std::string text = "old";
  const Status s = read_file(Path("a"), 1024, "the grid file", &text);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.kind(), StatusKind::kLimit);
  EXPECT_EQ(s.message(),
            Path("a") + ": the grid file is 1025 bytes, larger than the limit (limit 1 KiB)");
  EXPECT_EQ(text, "old");
}

TEST_F(FileIo, CountsAStreamThatHasNoSize) {
  // /dev/zero is endless: without the running count this would never return.
  std::string text;
  const Status s = read_file("/dev/zero", 1 << 20, "the network file", &text);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "/dev/zero: the network file is larger than the limit (limit 1 MiB)");
}

TEST_F(FileIo, MissingFilesAndFoldersHaveOneWording) {
  std::string text;
  Status s = read_file("/no/such/file.json", 10, "the grid file", &text);
  EXPECT_EQ(s.kind(), StatusKind::kIo);
  EXPECT_EQ(s.message(), "cannot read /no/such/file.json: No such file or directory");
  s = read_file(dir_.string(), 10, "the grid file", &text);
  EXPECT_EQ(s.message(), "cannot read " + dir_.string() + ": Is a directory");
  s = write_file("/no/such/dir/out.txt", "x");
  EXPECT_EQ(s.kind(), StatusKind::kIo);
  EXPECT_EQ(s.message(), "cannot write /no/such/dir/out.txt: No such file or directory");
  s = create_directories("/proc/loopscope_no/dir");
  EXPECT_EQ(s.message().rfind("cannot create the directory /proc/loopscope_no/dir: ", 0), 0u)
      << s.message();
}

TEST_F(FileIo, AFileAppearsOnlyWhenCommittedAndReplacesTheOldOne) {
  ASSERT_TRUE(write_file(Path("out"), "old").ok());
  {
    AtomicFile file(Path("out"));
    ASSERT_TRUE(file.open().ok());
    file.write("new ");
    file.write(std::string(3 << 20, 'y'));  // past the buffer: some bytes reach the disk
    EXPECT_EQ(Slurp(Path("out")), "old");
    EXPECT_EQ(EntryCount(), 2u);  // the file and its temporary
    EXPECT_EQ(file.bytes_written(), 4 + (3 << 20));
    ASSERT_TRUE(file.commit().ok());
  }
  EXPECT_EQ(Slurp(Path("out")), "new " + std::string(3 << 20, 'y'));
  EXPECT_EQ(EntryCount(), 1u);
}

TEST_F(FileIo, AnUnfinishedFileLeavesNothingBehind) {
  {
    AtomicFile file(Path("out"));
    ASSERT_TRUE(file.open().ok());
    file.write("partial");
  }
  EXPECT_EQ(EntryCount(), 0u);
  AtomicFile discarded(Path("out2"));
  ASSERT_TRUE(discarded.open().ok());
  discarded.discard();
  EXPECT_EQ(EntryCount(), 0u);
  EXPECT_FALSE(discarded.commit().ok());
}

// Pieces of `size` bytes of numbered text lines, each distinct.
std::vector<std::string> TextPieces(int count, size_t size) {
  std::vector<std::string> pieces;
  for (int k = 0; k < count; ++k) {
    std::string piece;
    for (int line = 0; piece.size() < size; ++line) {
      piece += "{\"piece\":" + std::to_string(k) + ",\"line\":" + std::to_string(line) + "}\n";
    }
    piece.resize(size);
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

// One gzip member of `pieces`, deflated one piece at a time on this thread, as the file's
// stream sees them when each piece is a whole buffer (1 MiB).
std::string GzipOnOneThread(const std::vector<std::string>& pieces) {
  z_stream z{};
  EXPECT_EQ(deflateInit2(&z, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY),
            Z_OK);
  std::string out;
  const auto deflate_piece = [&](std::string_view in, int flush) {
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
    z.avail_in = static_cast<uInt>(in.size());
    int rc = Z_OK;
    do {
      char chunk[1 << 16];
      z.next_out = reinterpret_cast<Bytef*>(chunk);
      z.avail_out = sizeof chunk;
      rc = deflate(&z, flush);
      out.append(chunk, sizeof chunk - z.avail_out);
    } while (z.avail_out == 0 || (flush == Z_FINISH && rc != Z_STREAM_END));
  };
  for (const std::string& piece : pieces) deflate_piece(piece, Z_NO_FLUSH);
  deflate_piece("", Z_FINISH);
  deflateEnd(&z);
  return out;
}

std::string Gunzip(const std::string& path) {
  gzFile in = gzopen(path.c_str(), "rb");
  EXPECT_NE(in, nullptr);
  std::string text;
  char buf[1 << 16];
  for (int got; (got = gzread(in, buf, sizeof buf)) > 0;)
    text.append(buf, static_cast<size_t>(got));
  gzclose(in);
  return text;
}

TEST_F(FileIo, AGzipFileOfManyBuffersHasTheBytesOfOneThreadsStream) {
  // Whole buffers go to the compressing thread while the next fills: the same stream in the
  // same order as compressing them here one after the other.
  const std::vector<std::string> pieces = TextPieces(6, size_t{1} << 20);
  AtomicFile file(Path("t.jsonl.gz"), FileCompression::kGzip);
  ASSERT_TRUE(file.open().ok());
  std::string all;
  for (const std::string& piece : pieces) {
    file.write(piece);
    all += piece;
  }
  ASSERT_TRUE(file.commit().ok());
  EXPECT_TRUE(Slurp(Path("t.jsonl.gz")) == GzipOnOneThread(pieces));
  EXPECT_TRUE(Gunzip(Path("t.jsonl.gz")) == all);
  EXPECT_EQ(file.bytes_written(), static_cast<int64_t>(all.size()));
}

TEST_F(FileIo, AGzipFileWrittenInRaggedPiecesReadsBackInOrder) {
  AtomicFile file(Path("t.gz"), FileCompression::kGzip);
  ASSERT_TRUE(file.open().ok());
  std::string all;
  for (const std::string& piece : TextPieces(40, 123457)) {  // buffers end inside pieces
    file.write(piece);
    all += piece;
  }
  ASSERT_TRUE(file.commit().ok());
  EXPECT_TRUE(Gunzip(Path("t.gz")) == all);
}

TEST_F(FileIo, AnUnfinishedGzipFileWithBuffersInFlightLeavesNothingBehind) {
  {
    AtomicFile file(Path("t.gz"), FileCompression::kGzip);
    ASSERT_TRUE(file.open().ok());
    for (const std::string& piece : TextPieces(5, size_t{1} << 20)) file.write(piece);
  }
  EXPECT_EQ(EntryCount(), 0u);
  AtomicFile discarded(Path("u.gz"), FileCompression::kGzip);
  ASSERT_TRUE(discarded.open().ok());
  for (const std::string& piece : TextPieces(3, size_t{1} << 20)) discarded.write(piece);
  discarded.discard();
  EXPECT_EQ(EntryCount(), 0u);
  EXPECT_FALSE(discarded.commit().ok());
}

TEST_F(FileIo, AFinishedFileWaitsUnderItsTemporaryName) {
  AtomicFile file(Path("out"));
  ASSERT_TRUE(file.open().ok());
  file.write("whole");
  ASSERT_TRUE(file.finish().ok());
  EXPECT_FALSE(fs::exists(Path("out")));
  EXPECT_EQ(Slurp(temporary_path_for(Path("out"))), "whole");
  ASSERT_TRUE(file.commit().ok());
  EXPECT_EQ(Slurp(Path("out")), "whole");
  EXPECT_EQ(EntryCount(), 1u);
}

TEST_F(FileIo, AnEarlierRunsEntriesAreFoundAndRemovedAndNothingElse) {
  ASSERT_TRUE(write_file(Path("frame_00001.png"), "a").ok());
  ASSERT_TRUE(write_file(Path("frame_00000.png"), "b").ok());
  ASSERT_TRUE(write_file(Path("notes.txt"), "mine").ok());
  fs::create_directories(dir_ / "checkpoint" / "deep");
  const auto ours = [](std::string_view n) {
    return n.rfind("frame_", 0) == 0 || n == "checkpoint";
  };
  const std::vector<std::string> found = entries_matching(dir_.string(), ours);
  EXPECT_EQ(found, (std::vector<std::string>{"checkpoint", "frame_00000.png", "frame_00001.png"}));
  ASSERT_TRUE(remove_entries(dir_.string(), found).ok());
  EXPECT_EQ(EntryCount(), 1u);
  EXPECT_EQ(Slurp(Path("notes.txt")), "mine");
  EXPECT_TRUE(entries_matching(Path("no_such_folder"), ours).empty());
}

TEST_F(FileIo, TemporaryNamesAreBesideThePathAndPerProcess) {
  EXPECT_EQ(temporary_path_for(Path("f.png")),
            Path("f.png") + ".tmp." + std::to_string(::getpid()));
  const std::string tmp = temporary_path_for(Path("f.png"));
  { std::ofstream(tmp) << "pixels"; }
  ASSERT_TRUE(commit_temporary(tmp, Path("f.png")).ok());
  EXPECT_EQ(Slurp(Path("f.png")), "pixels");
  EXPECT_FALSE(fs::exists(tmp));
  // A temporary that cannot be put in place is removed, and the error names the path.
  { std::ofstream(tmp) << "pixels"; }
  const Status s = commit_temporary(tmp, Path("missing/f.png"));
  EXPECT_EQ(s.message(), "cannot write " + Path("missing/f.png") + ": No such file or directory");
  EXPECT_FALSE(fs::exists(tmp));
}

}  // namespace
}  // namespace loopscope
