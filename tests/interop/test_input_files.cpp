// Input files are read bounded: only regular files (a symlink to one is fine), at most
// bicopter::kMaxInputFileBytes, each refusal a one-line diagnostic naming the file; and a
// UTF-8 byte order mark is skipped by every reader.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "bicopter/input_file.hpp"
#include "bicopter/interop/fis.hpp"
#include "bicopter/interop/fld.hpp"
#include "bicopter/interop/fll.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace bicopter::interop;

namespace {

const std::string kData = BICOPTER_INTEROP_DATA;

struct Refusal {
  const char* name;
  std::string (*make)(const std::string& dir);  // creates the input, returns its path
  const char* message;
};

void PrintTo(const Refusal& r, std::ostream* os) { *os << r.name; }

class RefusedInput : public ::testing::TestWithParam<Refusal> {};

TEST_P(RefusedInput, IsADiagnosticNotARead) {
  const std::string dir = interop_test::temp_dir(std::string("input-") + GetParam().name);
  const std::string path = GetParam().make(dir);
  const auto text = read_text_file(path);
  ASSERT_FALSE(text) << GetParam().name;
  EXPECT_EQ(text.error.format(), path + ": error: cannot open file: " + GetParam().message);
  if (fs::path(path).has_extension()) {  // a model: the same refusal
    const auto model = read_model_file(path);
    ASSERT_FALSE(model);
    EXPECT_EQ(model.error.format(), text.error.format());
  }
}

INSTANTIATE_TEST_SUITE_P(
    All, RefusedInput,
    ::testing::Values(Refusal{"device", [](const std::string&) { return std::string("/dev/zero"); },
                              "not a regular file (a device)"},
                      Refusal{"symlink_to_device",
                              [](const std::string& dir) {
                                const std::string p = dir + "/zero.fll";
                                fs::remove(p);
                                fs::create_symlink("/dev/zero", p);
                                return p;
                              },
                              "not a regular file (a device)"},
                      Refusal{"directory",
                              [](const std::string& dir) {
                                fs::create_directories(dir + "/model.fis");
                                return dir + "/model.fis";
                              },
                              "not a regular file (a directory)"},
                      Refusal{"fifo",  // opening must not wait for a writer
                              [](const std::string& dir) {
                                const std::string p = dir + "/pipe.fll";
                                fs::remove(p);
                                ::mkfifo(p.c_str(), 0600);
                                return p;
                              },
                              "not a regular file (a FIFO)"},
                      Refusal{
                          "over_the_limit",  // sparse: costs no disk and is refused before a read
                          [](const std::string& dir) {
                            const std::string p = dir + "/huge.fll";
                            std::ofstream(p).close();
                            fs::resize_file(p, bicopter::kMaxInputFileBytes + 1);
                            return p;
                          },
                          "larger than 64 MiB (67108865 bytes)"},
                      Refusal{"missing", [](const std::string& dir) { return dir + "/nope.fll"; },
                              "No such file or directory"}));

TEST(InputFile, AtTheLimitIsRead) {
  const std::string dir = interop_test::temp_dir("input-limit");
  const std::string p = dir + "/small.fld";
  { std::ofstream(p) << "x\n1\n"; }
  std::string text;
  EXPECT_EQ(bicopter::read_input_file(p, text, 4), "");
  EXPECT_EQ(text, "x\n1\n");
  EXPECT_EQ(bicopter::read_input_file(p, text, 3), "larger than 3 bytes (4 bytes)");
  EXPECT_EQ(text, "");
}

TEST(InputFile, ProcFilesOfSizeZeroAreReadUpToTheLimit) {
  std::string text;
  EXPECT_EQ(bicopter::read_input_file("/proc/self/status", text), "");
  EXPECT_NE(text.find("Name:"), std::string::npos);
}

// The same model with and without a byte order mark reads the same, in every format.
const std::string kBom = "\xEF\xBB\xBF";

struct ModelFormat {
  const char* name;
  const char* file;
  Expected<Model> (*read)(const std::string&, const std::string&);
  Expected<std::string> (*write)(const Model&);
};

void PrintTo(const ModelFormat& f, std::ostream* os) { *os << f.name; }

class ByteOrderMarkInModels : public ::testing::TestWithParam<ModelFormat> {};

TEST_P(ByteOrderMarkInModels, IsSkipped) {
  const ModelFormat& f = GetParam();
  const std::string text = interop_test::slurp(kData + "/" + f.file);
  const auto plain = f.read(text, f.file);
  const auto marked = f.read(kBom + text, f.file);
  ASSERT_TRUE(plain) << plain.error.format();
  ASSERT_TRUE(marked) << marked.error.format();
  EXPECT_EQ(*f.write(*marked.value).value, *f.write(*plain.value).value);
}

INSTANTIATE_TEST_SUITE_P(FllAndFis, ByteOrderMarkInModels,
                         ::testing::Values(ModelFormat{"fll", "demo.fll", &read_fll, &write_fll},
                                           ModelFormat{"fis", "rig.fis", &read_fis, &write_fis}),
                         [](const ::testing::TestParamInfo<ModelFormat>& p) {
                           return std::string(p.param.name);
                         });

TEST(ByteOrderMark, IsSkippedByTheFldReaderAndIsNoHeader) {
  const auto d = read_fld(kBom + "1 2\n3 4\n", "in.fld", 2);
  ASSERT_TRUE(d) << d.error.format();
  EXPECT_TRUE(d.value->header.empty());  // "\xEF\xBB\xBF1" is not a header word
  ASSERT_EQ(d.value->rows.size(), 2u);
  EXPECT_EQ(d.value->rows[0].values, (std::vector<double>{1, 2}));
}

TEST(ByteOrderMark, ColumnsCountFromAfterIt) {
  const auto m = read_fll(kBom + "Engine: e\nInputVariable: x\n  rnage: 0 1\n", "t.fll");
  ASSERT_FALSE(m);
  EXPECT_EQ(m.error.format(), "t.fll:3:3: error: unknown key 'rnage' in InputVariable");
  const auto first = read_fll(kBom + "Engin: e\n", "t.fll");
  ASSERT_FALSE(first);
  EXPECT_EQ(first.error.format().rfind("t.fll:1:1: error: ", 0), 0u) << first.error.format();
}

}  // namespace
