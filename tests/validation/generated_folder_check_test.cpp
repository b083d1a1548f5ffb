// `loong validate --generated DIR` trusts nothing in DIR (issue 16, item 2): a folder generated
// from another airframe under the same name, or one whose declared sizes were edited, is an
// error naming the file and the item before any of its code runs; the untouched copy passes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "airframe/airframe.hpp"
#include "validation/generated_folder.hpp"
#include "validation/validate.hpp"

namespace loong::validation {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}
fs::path root() {
  return fs::path(LOONG_BINARY_DIR) / "validation_generated_check";
}

// The default airframe's folder, generated once; each test works on a copy.
const fs::path& expected() {
  static const fs::path dir = [] {
    const fs::path d = root() / "expected";
    fs::remove_all(d);
    generate_folder(airframe::load_airframe(LOONG_SOURCE_DIR "/airframes/default.yaml"), d);
    return d;
  }();
  return dir;
}
fs::path copy_of_expected(const std::string& tag) {
  const fs::path d = root() / tag;
  fs::remove_all(d);
  fs::copy(expected(), d, fs::copy_options::recursive);
  return d;
}

// The message of check_generated_folder's error ("" when it passes).
std::string error_of(const fs::path& dir) {
  try {
    check_generated_folder(dir, expected(), "loong_default");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// Another airframe's YAML under the default's name.
fs::path renamed(const std::string& airframe, const std::string& tag) {
  std::string yaml = read(fs::path(LOONG_SOURCE_DIR) / "airframes" / airframe);
  const std::size_t at = yaml.find("\nname:");
  EXPECT_NE(at, std::string::npos);
  yaml.replace(at, yaml.find('\n', at + 1) - at, "\nname: loong_default");
  const fs::path f = root() / (tag + ".yaml");
  fs::create_directories(root());
  write(f, yaml);
  return f;
}

TEST(GeneratedFolderCheck, UntouchedCopyAndEditedSourcesPass) {
  const fs::path d = copy_of_expected("untouched");
  EXPECT_EQ(error_of(d), "");
  // The C sources are what validation measures: editing them is not this check's business.
  write(d / "loong_default_model.c", read(d / "loong_default_model.c") + "\n/* edited */\n");
  EXPECT_EQ(error_of(d), "");
}

TEST(GeneratedFolderCheck, AnotherAirframeUnderTheSameNameIsAClearError) {
  struct Case {
    const char* airframe;
    const char* file;
    const char* item;
  };
  // hexa: 21 states; fmax25: the same dimensions and mass, only the thrust limit (the rotor
  // thrusts are states: LRTI_UBX) differs.
  for (const Case& c : {Case{"hexa_heavy.yaml", "loong_default_config.h", "LQP_NX is 21"},
                        Case{"fmax25.yaml", "loong_default_config.h", "LRTI_UBX"},
                        Case{"racer_5inch.yaml", "loong_default_config.h", ""}}) {
    SCOPED_TRACE(c.airframe);
    const fs::path d = root() / (std::string("other_") + c.airframe);
    fs::remove_all(d);
    generate_folder(airframe::load_airframe(renamed(c.airframe, c.airframe).string()), d);
    const std::string e = error_of(d);
    EXPECT_NE(e.find(d.string()), std::string::npos) << e;
    EXPECT_NE(e.find(c.file), std::string::npos) << e;
    EXPECT_NE(e.find(c.item), std::string::npos) << e;
    EXPECT_NE(e.find("another airframe"), std::string::npos) << e;
  }
}

TEST(GeneratedFolderCheck, EditedSizesAreErrorsNamingFileAndItem) {
  struct Case {
    const char* file;
    const char* from;
    const char* to;
    const char* expect;
  };
  const Case cases[] = {
      // JSON metadata: the scratch the caller allocates, an output's nonzeros.
      {"loong_default_ocp.json", "\"work_size\": 1489", "\"work_size\": 10",
       "function loong_default_stage: work_size 10, the airframe's is 1489"},
      {"loong_default_model.json", "\"nnz\": 19", "\"nnz\": 18", "loong_default_model.json"},
      // The header the C code is compiled with.
      {"loong_default_ocp.h", "LOONG_DEFAULT_STAGE_WORK_SIZE 1489",
       "LOONG_DEFAULT_STAGE_WORK_SIZE 14", "LOONG_DEFAULT_STAGE_WORK_SIZE is 14"},
      {"loong_default_config.h", "#define LRTI_NG 16", "#define LRTI_NG 64", "LRTI_NG is 64"},
      {"loong_default_config.h", "#define LRTI_N 20", "#define LRTI_N 20\n#define LRTI_N 40",
       "LRTI_N is 20 | 40"},
      {"loong_default_ocp.json", "{", "[", "not valid JSON"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.expect);
    const fs::path d = copy_of_expected("edited");
    std::string text = read(d / c.file);
    const std::size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, std::string(c.from).size(), c.to);
    write(d / c.file, text);
    const std::string e = error_of(d);
    EXPECT_NE(e.find(c.file), std::string::npos) << e;
    EXPECT_NE(e.find(c.expect), std::string::npos) << e;
  }
}

TEST(GeneratedFolderCheck, MissingLinkedOrHugeFilesAreErrors) {
  {
    const fs::path d = copy_of_expected("missing");
    fs::remove(d / "loong_default_ocp.json");
    EXPECT_NE(error_of(d).find("has no loong_default_ocp.json"), std::string::npos);
  }
  {
    const fs::path d = copy_of_expected("link");
    fs::remove(d / "loong_default_ocp.h");
    fs::create_symlink(expected() / "loong_default_ocp.h", d / "loong_default_ocp.h");
    EXPECT_NE(error_of(d).find("loong_default_ocp.h is not a regular file"), std::string::npos);
  }
  {
    const fs::path d = copy_of_expected("huge");
    fs::resize_file(d / "loong_default_model.json", (64u << 20) + 1);  // sparse: no disk use
    EXPECT_NE(error_of(d).find("loong_default_model.json is 67108865 bytes"), std::string::npos);
  }
  {
    const fs::path d = copy_of_expected("extra_function");
    std::string text = read(d / "loong_default_ocp.json");
    const std::size_t at = text.find("\"name\": \"loong_default_terminal\"");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 32, "\"name\": \"loong_default_rogue\"");
    write(d / "loong_default_ocp.json", text);
    const std::string e = error_of(d);
    EXPECT_NE(e.find("no function loong_default_terminal"), std::string::npos) << e;
  }
}

// Through validate(): the error comes before the reference is built or anything compiled.
TEST(GeneratedFolderCheck, ValidateRejectsAnotherAirframesFolderBeforeRunningIt) {
  const fs::path d = root() / "validate_other";
  fs::remove_all(d);
  generate_folder(airframe::load_airframe(renamed("hexa_heavy.yaml", "validate_hexa").string()), d);
  ValidateOptions o;
  o.airframe = LOONG_SOURCE_DIR "/airframes/default.yaml";
  o.generated_dir = d;
  o.work_dir = root() / "validate_work";
  o.keep_work_dir = true;
  fs::remove_all(o.work_dir);
  try {
    (void)validate(o);
    FAIL() << "validate accepted another airframe's folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("LQP_NX is 21"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(o.work_dir / "under_test")) << "nothing was compiled";
}

}  // namespace
}  // namespace loong::validation
