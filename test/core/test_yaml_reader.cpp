#include <gtest/gtest.h>

#include "coder/core/error.h"
#include "coder/core/yaml_reader.h"

namespace coder {
namespace core {
namespace {

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlReader, ReadsTypedValuesAndKeepsDefaults) {
  const auto r = YamlReader::fromString("a: 3\nb: 0.5\nc: hello\nd: true\ns: {x: [1, 2]}\n", "t");
  int a = 0;
  double b = 0;
  std::string c;
  bool d = false;
  int absent = 42;
  std::vector<double> x;
  r.read("a", &a, 0, 10);
  r.read("b", &b, 0.0, 1.0);
  r.read("c", &c);
  r.read("d", &d);
  r.read("absent", &absent, 0, 100);
  r.section("s").read("x", &x, 2, 0.0, 5.0);
  r.finish();
  EXPECT_EQ(a, 3);
  EXPECT_DOUBLE_EQ(b, 0.5);
  EXPECT_EQ(c, "hello");
  EXPECT_TRUE(d);
  EXPECT_EQ(absent, 42);
  EXPECT_EQ(x, (std::vector<double>{1.0, 2.0}));
}

TEST(YamlReader, UnknownKeyIsNamedWithTheFileAndValidKeys) {
  const auto r = YamlReader::fromString("sac:\n  batch_size: 4\n  batchsize: 5\n", "cfg.yaml");
  int batch = 0;
  r.section("sac").read("batch_size", &batch, 1, 100);
  const std::string e = errorOf([&] { r.finish(); });
  EXPECT_NE(e.find("cfg.yaml: unknown key 'sac.batchsize'"), std::string::npos) << e;
  EXPECT_NE(e.find("valid keys here: batch_size"), std::string::npos) << e;
}

TEST(YamlReader, OutOfRangeAndWrongTypeAreNamed) {
  const auto r = YamlReader::fromString("n: 0\nm: abc\nv: [1, 9]\n", "f.yaml");
  int n = 1;
  int m = 1;
  std::vector<double> v;
  EXPECT_NE(
      errorOf([&] { r.read("n", &n, 1, 10); }).find("f.yaml: key 'n': value 0 is outside [1, 10]"),
      std::string::npos);
  EXPECT_EQ(n, 1);
  EXPECT_NE(
      errorOf([&] { r.read("m", &m, 1, 10); }).find("key 'm': expected an integer, got 'abc'"),
      std::string::npos);
  EXPECT_NE(errorOf([&] { r.read("v", &v, 2, 0.0, 5.0); }).find("key 'v[1]': value 9"),
            std::string::npos);
}

TEST(YamlReader, EnumListsAllowedValues) {
  const auto r = YamlReader::fromString("device: tpu\n", "f.yaml");
  std::string device = "cpu";
  const std::string e = errorOf([&] { r.readEnum("device", &device, {"cpu", "cuda"}); });
  EXPECT_NE(e.find("value 'tpu' is not one of: cpu, cuda"), std::string::npos) << e;
}

TEST(YamlReader, SyntaxErrorsAndMissingFilesNameTheSource) {
  EXPECT_NE(errorOf([] {
              YamlReader::fromString("a: [1, 2\n", "bad.yaml");
            }).find("bad.yaml: invalid YAML at line"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              YamlReader::fromFile("/nonexistent/x.yaml");
            }).find("/nonexistent/x.yaml: cannot open config file"),
            std::string::npos);
  EXPECT_NE(
      errorOf([] { YamlReader::fromString("- 1\n- 2\n", "list.yaml"); }).find("expected a mapping"),
      std::string::npos);
}

TEST(YamlReader, SectionThatIsNotAMappingIsRejected) {
  const auto r = YamlReader::fromString("sac: 3\n", "f.yaml");
  EXPECT_NE(errorOf([&] { r.section("sac"); }).find("key 'sac': expected a mapping"),
            std::string::npos);
}

}  // namespace
}  // namespace core
}  // namespace coder
