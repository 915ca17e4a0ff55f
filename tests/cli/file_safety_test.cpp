// File safety of every host program, end to end through the built binaries (`stiffis`,
// `stiffis-firmware`): output that cannot be written is an error with its errno text; an input
// file that is a directory, a device, a FIFO or too big is refused with the reason, never
// parsed or read without bound; an output file is replaced atomically, keeps its mode and is
// refused when it is a symlink, hard-linked or read-only. Plus the messages of issue 9 that
// name the real cause (config FILE:LINE of a binding, counts, `kin` as read, one CSV header
// rule). STIFFIS_CLI_BINARY / STIFFIS_FIRMWARE_BINARY run them against another build.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "text_files.h"
#include "tree_paths.h"

namespace fs = std::filesystem;
using stiffis::test::Outcome;
using stiffis::test::read_text;
using stiffis::test::write_text;

namespace {

using stiffis::test::kShipped;
using stiffis::test::kSource;
using stiffis::test::mode_of;
using stiffis::test::scratch;

// Runs the shell `command` in `dir` with $STIFFIS, $FIRMWARE and $SRC set; its stdout and
// stderr are captured unless the command redirects them itself. An old build that reads
// /dev/zero without bound is held to 2 GB of address space and 60 s instead of taking the host.
Outcome sh(const fs::path& dir, const std::string& command) {
  const std::string limits =
#if defined(STIFFIS_SANITIZED)
      "";  // ASan reserves terabytes of address space
#elif defined(STIFFIS_EMULATED)
      "";  // qemu-user reserves the guest's address space up front (qemu-arm: 4 GiB)
#else
      "ulimit -v 2000000; ";
#endif
  const std::string line =
      "cd '" + dir.string() + "' && export STIFFIS='" + stiffis::test::kStiffis + "' FIRMWARE='" +
      stiffis::test::program("STIFFIS_FIRMWARE_BINARY", "stiffis-firmware") + "' SRC='" + kSource +
      "' && (" + limits + "timeout 60 " + command + ") >.stdout 2>.stderr </dev/null";
  const int status = std::system(line.c_str());
  Outcome r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_text(dir / ".stdout");
  r.err = read_text(dir / ".stderr");
  fs::remove(dir / ".stdout");
  fs::remove(dir / ".stderr");
  return r;
}

// `command` fails with exit 1 and exactly `err` on stderr.
void expect_fails(const fs::path& dir, const std::string& command, const std::string& err) {
  const Outcome r = sh(dir, command);
  EXPECT_EQ(r.exit_code, 1) << command;
  EXPECT_EQ(r.err, err) << command;
}

std::string postures_csv(const char* header = "q1,q2,q3,q4,q5,q6") {
  std::string csv = std::string(header) + "\n";
  for (int i = 0; i < 2000; ++i) csv += "0.1,-1.2,1.3,-0.4,0.5,0.6\n";
  return csv;
}

// The commands of every program that write to stdout, each with input that makes it write.
std::vector<std::string> writing_commands(const fs::path& dir) {
  write_text(dir / "q.csv", postures_csv());
  std::string eval_csv = "stiffness,deformation,damping\n";
  for (int i = 0; i < 2000; ++i) eval_csv += "1200,0.04,0.05\n";
  write_text(dir / "eval.csv", eval_csv);
  return {
      "\"$STIFFIS\" check \"$SRC/rules/ur5e_stability_as_printed.fcl\"",
      "\"$STIFFIS\" eval \"$SRC/rules/ur5e_stability.fcl\" --set stiffness=1200 "
      "--set deformation=0.04 --set damping=0.05",
      "\"$STIFFIS\" eval \"$SRC/rules/ur5e_stability.fcl\" --set stiffness=1200 "
      "--set deformation=0.04 --set damping=0.05 --explain",
      "\"$STIFFIS\" eval \"$SRC/rules/ur5e_stability.fcl\" <eval.csv",
      "\"$STIFFIS\" kin --robot ur5e <q.csv",
      "\"$STIFFIS\" stiffness --robot ur5e <q.csv",
      "\"$STIFFIS\" calibrate \"$SRC/rules/calibration/ur5e_study_fea.csv\" --groups 1-3,4-6",
      "\"$STIFFIS\" --help",
      "\"$STIFFIS\" kin --help",
      "\"$FIRMWARE\" --config \"$SRC/firmware/stiffis.conf\" --check",
      "\"$FIRMWARE\" --help",
  };
}

}  // namespace

// ---- item 3: write errors -------------------------------------------------------------------

TEST(WriteErrors, AFullStdoutIsAnErrorWithItsErrnoTextInEveryProgram) {
  const fs::path dir = scratch();
  for (const std::string& command : writing_commands(dir)) {
    const Outcome ok = sh(dir, command + " >/dev/null");
    EXPECT_EQ(ok.exit_code, 0) << command << "\n" << ok.err;
    const Outcome r = sh(dir, command + " >/dev/full");
    EXPECT_EQ(r.exit_code, 1) << command << "\n" << r.err;
    EXPECT_NE(r.err.find(": stdout: No space left on device\n"), std::string::npos)
        << command << "\n"
        << r.err;
  }
}

TEST(WriteErrors, AClosedStdoutIsAnErrorWithItsErrnoTextInEveryProgram) {
  const fs::path dir = scratch();
  for (const std::string& command : writing_commands(dir)) {
    const Outcome r = sh(dir, command + " >&-");
    EXPECT_EQ(r.exit_code, 1) << command << "\n" << r.err;
    EXPECT_NE(r.err.find(": stdout: Bad file descriptor\n"), std::string::npos) << command << "\n"
                                                                                << r.err;
  }
}

TEST(WriteErrors, TheMessageNamesTheProgramOnce) {
  const fs::path dir = scratch();
  (void)writing_commands(dir);
  expect_fails(dir, "\"$STIFFIS\" eval \"$SRC/rules/ur5e_stability.fcl\" <eval.csv >/dev/full",
               "stiffis eval: stdout: No space left on device\n");
  expect_fails(dir, "\"$FIRMWARE\" --config \"$SRC/firmware/stiffis.conf\" --check >/dev/full",
               "stiffis-firmware: stdout: No space left on device\n");
}

TEST(WriteErrors, AClosedStdoutDoesNotMakeAnOpenedFileTheOutput) {
  // With descriptor 1 closed, the next open() returns 1: the temporary file of convert (or a
  // rule file) would receive what the program prints.
  const fs::path dir = scratch();
  const Outcome r = sh(dir, "\"$STIFFIS\" convert \"$SRC/rules/ur5e_stability.fcl\" out.fis >&-");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(dir / "out.fis").rfind("[System]", 0), 0u);
}

// ---- item 4: bounded, checked reads ---------------------------------------------------------

TEST(BoundedReads, ARuleFileMustBeABoundedRegularFile) {
  const fs::path dir = scratch();
  fs::create_directory(dir / "d.fcl");
  fs::create_symlink("/dev/zero", dir / "zero.fcl");
  ASSERT_EQ(::mkfifo((dir / "fifo.fis").c_str(), 0600), 0);
  write_text(dir / "big.fcl", std::string((4u << 20) + 1, ' '));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"d.fcl", "is a directory"},
      {"zero.fcl", "is not a regular file (a character device)"},
      {"fifo.fis", "is not a regular file (a FIFO)"},
      {"big.fcl", "is larger than 4 MiB, the limit for a rule file"},
      {"missing.fcl", "No such file or directory"},
  };
  for (const auto& [file, reason] : cases) {
    const Outcome r = sh(dir, "\"$STIFFIS\" check " + file);
    EXPECT_EQ(r.exit_code, 1) << file;
    EXPECT_EQ(r.out, file + ": error: cannot read: " + reason + "\n") << r.err;
    for (const std::string& sub : {std::string("eval ") + file + " --set x=1",
                                   std::string("convert ") + file + " out.fcl"}) {
      expect_fails(dir, "\"$STIFFIS\" " + sub, file + ": error: cannot read: " + reason + "\n");
    }
  }
}

TEST(BoundedReads, RobotAndCsvFilesToo) {
  const fs::path dir = scratch();
  fs::create_directory(dir / "d.robot");
  write_text(dir / "q.csv", postures_csv());
  expect_fails(dir, "\"$STIFFIS\" kin --robot-file d.robot <q.csv",
               "stiffis kin: d.robot: cannot read robot file: is a directory\n");
  expect_fails(dir, "\"$STIFFIS\" stiffness --robot-file /dev/zero <q.csv",
               "stiffis stiffness: /dev/zero: cannot read robot file: is not a regular file (a "
               "character device)\n");
  fs::create_directory(dir / "d.csv");
  expect_fails(dir, "\"$STIFFIS\" calibrate d.csv",
               "stiffis calibrate: d.csv: cannot read: is a directory\n");
  // A CSV file may be a pipe (documented): it is read to its end, within the limit.
  const Outcome r = sh(dir,
                       "cat \"$SRC/rules/calibration/ur5e_study_fea.csv\" | \"$STIFFIS\" "
                       "calibrate /dev/stdin --groups 1-3,4-6");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  expect_fails(dir, "\"$STIFFIS\" calibrate /dev/zero",
               "stiffis calibrate: /dev/zero: cannot read: is larger than 64 MiB, the limit for a "
               "CSV file\n");
}

TEST(BoundedReads, CsvOnStdinIsBoundedPerRecord) {
  const fs::path dir = scratch();
  for (const char* command : {"eval \"$SRC/rules/ur5e_stability.fcl\"", "kin --robot ur5e",
                              "stiffness --robot ur5e", "calibrate -"}) {
    const Outcome r = sh(dir, std::string("\"$STIFFIS\" ") + command + " </dev/zero");
    EXPECT_EQ(r.exit_code, 1) << command;
    EXPECT_NE(r.err.find("stdin:1: record longer than 1 MiB (is this a CSV file?)\n"),
              std::string::npos)
        << command << ": " << r.err.substr(0, 300);
  }
}

TEST(BoundedReads, AFailedReadOfStdinSaysWhy) {
  // The shell opens a directory for `<`; read(2) then fails with EISDIR: that is the message,
  // not "empty input, expected a header".
  const fs::path dir = scratch();
  for (const char* command : {"eval \"$SRC/rules/ur5e_stability.fcl\"", "kin --robot ur5e"}) {
    const Outcome r = sh(dir, std::string("\"$STIFFIS\" ") + command + " <.");
    EXPECT_EQ(r.exit_code, 1) << command;
    EXPECT_NE(r.err.find("stdin:1: read failed: Is a directory\n"), std::string::npos)
        << command << ": " << r.err;
  }
}

TEST(BoundedReads, FirmwareConfigRuleAndRobotFiles) {
  const fs::path dir = scratch();
  fs::create_directory(dir / "d.conf");
  fs::create_directory(dir / "d.fcl");
  fs::create_symlink("/dev/zero", dir / "zero.fcl");
  fs::create_directory(dir / "d.robot");
  expect_fails(dir, "\"$FIRMWARE\" --config d.conf --check",
               "d.conf: error: cannot read config file: is a directory\n");
  write_text(dir / "a.conf", "rule_file = d.fcl\n");
  expect_fails(dir, "\"$FIRMWARE\" --config a.conf --check",
               "d.fcl: error: cannot read rule file: is a directory\n");
  write_text(dir / "b.conf", "rule_file = zero.fcl\n");
  expect_fails(dir, "\"$FIRMWARE\" --config b.conf --check",
               "zero.fcl: error: cannot read rule file: is not a regular file (a character "
               "device)\n");
  write_text(dir / "c.conf", "rule_file = " + kShipped + "\nrobot_file = d.robot\n");
  expect_fails(dir, "\"$FIRMWARE\" --config c.conf --check",
               "c.conf:2: error: cannot read robot file 'd.robot': is a directory\n");
}

// ---- item 2: replacing an output file -------------------------------------------------------

TEST(ConvertOutput, APlantedSymlinkAtTheOldTemporaryNameIsNotFollowed) {
  const fs::path dir = scratch();
  write_text(dir / "victim.txt", "precious\n");
  fs::create_symlink("victim.txt", dir / "v.fis.tmp");
  const Outcome r = sh(dir, "\"$STIFFIS\" convert \"$SRC/rules/ur5e_stability.fcl\" v.fis");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(dir / "victim.txt"), "precious\n");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir / "v.fis")));
  EXPECT_EQ(read_text(dir / "v.fis").rfind("[System]", 0), 0u);
}

TEST(ConvertOutput, KeepsTheModeAndLeavesNoTemporaryFile) {
  const fs::path dir = scratch();
  write_text(dir / "out.fis", "old\n");
  ASSERT_EQ(::chmod((dir / "out.fis").c_str(), 0600), 0);
  const Outcome r = sh(dir, "\"$STIFFIS\" convert \"$SRC/rules/ur5e_stability.fcl\" out.fis");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(mode_of(dir / "out.fis"), 0600u);
  EXPECT_NE(read_text(dir / "out.fis"), "old\n");
  std::size_t entries = 0;
  for (const auto& entry : fs::directory_iterator(dir)) entries += entry.exists() ? 1u : 0u;
  EXPECT_EQ(entries, 1u);
}

TEST(ConvertOutput, RefusesASymlinkedHardLinkedOrReadOnlyOutAndSaysWhy) {
  const fs::path dir = scratch();
  write_text(dir / "target.fis", "old\n");
  fs::create_symlink("target.fis", dir / "link.fis");
  write_text(dir / "a.fis", "old\n");
  fs::create_hard_link(dir / "a.fis", dir / "b.fis");
  write_text(dir / "ro.fis", "old\n");
  ASSERT_EQ(::chmod((dir / "ro.fis").c_str(), 0444), 0);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"link.fis", "is a symbolic link (not followed; give the target's path)"},
      {"a.fis",
       "has 2 hard links (replacing it would split it from the others; write to a new name)"},
      {"ro.fis", "is read-only"},
      {"no/out.fis", "cannot create a temporary file in no: No such file or directory"},
  };
  for (const auto& [out, reason] : cases) {
    expect_fails(dir, "\"$STIFFIS\" convert \"$SRC/rules/ur5e_stability.fcl\" " + out,
                 out + ": error: cannot write: " + reason + "\n");
  }
  EXPECT_TRUE(fs::is_symlink(dir / "link.fis"));
  EXPECT_EQ(read_text(dir / "target.fis"), "old\n");
  EXPECT_EQ(read_text(dir / "b.fis"), "old\n");
  EXPECT_EQ(fs::hard_link_count(dir / "a.fis"), 2u);
  EXPECT_EQ(read_text(dir / "ro.fis"), "old\n");
}

TEST(ConvertOutput, TheHelpStatesTheChoices) {
  const fs::path dir = scratch();
  const Outcome r = sh(dir, "\"$STIFFIS\" convert --help");
  EXPECT_NE(r.out.find("OUT is replaced atomically"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("symbolic link (it is not followed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("several hard links"), std::string::npos) << r.out;
}

TEST(SurfaceOutput, FiguresAndCsvAreReplacedTheSameWay) {
  const fs::path dir = scratch();
  write_text(dir / "victim.txt", "precious\n");
  for (const char* ext : {"png", "svg", "csv"}) {
    const std::string link = std::string("link.") + ext;
    fs::create_symlink("victim.txt", dir / link);
    expect_fails(
        dir, "\"$STIFFIS\" surface \"$SRC/rules/ur5e_stability.fcl\" --mf stiffness --out " + link,
        "stiffis surface: " + link +
            ": cannot write: is a symbolic link (not followed; give the target's "
            "path)\n");
    const std::string out = std::string("out.") + ext;
    write_text(dir / out, "old\n");
    ASSERT_EQ(::chmod((dir / out).c_str(), 0640), 0);
    const Outcome r = sh(dir,
                         "\"$STIFFIS\" surface \"$SRC/rules/ur5e_stability.fcl\" --x stiffness "
                         "--y damping --grid 5 --out " +
                             out);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(mode_of(dir / out), 0640u) << ext;
    EXPECT_GT(fs::file_size(dir / out), 100u) << ext;
  }
  EXPECT_EQ(read_text(dir / "victim.txt"), "precious\n");
  EXPECT_EQ(read_text(dir / "out.png").substr(1, 3), "PNG");
}

// ---- messages that must name the real cause -------------------------------------------------

TEST(Messages, KinEchoesTheAnglesAsRead) {
  const fs::path dir = scratch();
  write_text(dir / "q.csv", "q1,q2,q3,q4,q5,q6\n0.50,-1.5e0,1.0,-0,+0.25,0\n");
  const Outcome r = sh(dir, "\"$STIFFIS\" kin --robot ur5e <q.csv");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string row = r.out.substr(r.out.find('\n') + 1);
  EXPECT_EQ(row.rfind("0.50,-1.5e0,1.0,-0,+0.25,0,", 0), 0u) << row.substr(0, 80);
}

TEST(Messages, OneHeaderRuleForEverySubcommand) {
  // eval matches input names ignoring case; kin, stiffness and calibrate do the same.
  const fs::path dir = scratch();
  write_text(dir / "q.csv", "Q1,Q2,Q3,Q4,Q5,Q6\n0.1,-1.2,1.3,-0.4,0.5,0.6\n");
  for (const char* command : {"kin --robot ur5e", "stiffness --robot ur5e"}) {
    const Outcome r = sh(dir, std::string("\"$STIFFIS\" ") + command + " <q.csv");
    EXPECT_EQ(r.exit_code, 0) << command << ": " << r.err;
  }
  std::string study = read_text(kSource + "/rules/calibration/ur5e_study_fea.csv");
  study.replace(0, study.find('\n'),
                "ID,Q1_DEG,Q2_deg,q3_Deg,q4_deg,q5_deg,q6_deg,FX_N,fy_n,fz_n,D_M");
  write_text(dir / "study.csv", study);
  const Outcome r = sh(dir, "\"$STIFFIS\" calibrate study.csv --groups 1-3,4-6");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // Names that differ only in case are one name: a duplicate, said so.
  write_text(dir / "dup.csv", "q1,Q1,q2,q3,q4,q5,q6\n");
  expect_fails(dir, "\"$STIFFIS\" kin --robot ur5e <dup.csv",
               "stiffis kin: stdin:1: header column 2: duplicate column name 'Q1' (as 'q1': case "
               "is ignored)\n");
}

TEST(Messages, CountsAreSingularForOne) {
  const fs::path dir = scratch();
  write_text(dir / "one.fcl",
             "FUNCTION_BLOCK one\nVAR_INPUT\n  stiffness : REAL;\nEND_VAR\nVAR_OUTPUT\n"
             "  stability : REAL;\nEND_VAR\nFUZZIFY stiffness\n  RANGE := (0 .. 10);\n"
             "  TERM low := (0, 1) (10, 0);\n  TERM high := (0, 0) (10, 1);\nEND_FUZZIFY\n"
             "DEFUZZIFY stability\n  RANGE := (0 .. 1);\n  TERM less := (0, 1) (0.5, 0);\n"
             "  TERM moderate := (0, 0) (0.5, 1) (1, 0);\n  TERM high := (0.5, 0) (1, 1);\n"
             "  METHOD : COG;\nEND_DEFUZZIFY\nRULEBLOCK rules\n  AND : MIN;\n"
             "  RULE 1 : IF stiffness IS low THEN stability IS less;\n"
             "  RULE 2 : IF stiffness IS high THEN stability IS high;\nEND_RULEBLOCK\n"
             "END_FUNCTION_BLOCK\n");
  Outcome r = sh(dir, "\"$STIFFIS\" check one.fcl");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.err.find("(2 rules, 1 input, 1 output)"), std::string::npos) << r.err;
  write_text(dir / "one.conf", "rule_file = one.fcl\ninput.stiffness = working_stiffness\n");
  r = sh(dir, "\"$FIRMWARE\" --config one.conf --check");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(1 input, 2 rules)"), std::string::npos) << r.out;
  r = sh(dir, "\"$STIFFIS\" convert one.fcl one.fis");
  EXPECT_EQ(r.err, "stiffis convert: wrote one.fis (2 rules)\n");
}

TEST(Messages, FirmwareBindingErrorsNameTheConfigLine) {
  const fs::path dir = scratch();
  const std::string rules = "rule_file = " + kShipped + "\n";
  write_text(dir / "a.conf", rules +
                                 "input.stiffness = working_stiffness\n"
                                 "input.deformation = deformation\n"
                                 "input.damping = damping\n"
                                 "input.pressure = damping\n");
  expect_fails(dir, "\"$FIRMWARE\" --config a.conf --check",
               "a.conf:5: error: input.pressure is bound, but the rule file has no input "
               "'pressure'; rule file " +
                   kShipped + "\n");
  write_text(dir / "b.conf", rules + "# the output\nstability_output = risk\n");
  expect_fails(dir, "\"$FIRMWARE\" --config b.conf --check",
               "b.conf:3: error: the rule file has no output 'risk' (set stability_output); "
               "rule file " +
                   kShipped + "\n");
  write_text(dir / "c.conf", rules + "input.stiffness = working_stiffness\n");
  const Outcome r = sh(dir, "\"$FIRMWARE\" --config c.conf --check");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("; config c.conf\n"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.rfind(kShipped + ":", 0), 0u) << r.err;
}

TEST(Messages, FirmwareRefusesACpuTheProcessCannotUse) {
  const fs::path dir = scratch();
  write_text(dir / "a.conf", "rule_file = " + kShipped + "\n\ncpu = 1023\n");
  const Outcome r = sh(dir, "\"$FIRMWARE\" --config a.conf --check");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(
      r.err.rfind("a.conf:3: error: cpu 1023 is not available to this process (available: ", 0), 0u)
      << r.err;
}

// The core's RecordSet refused record 257 ("more than 256 records"); the host calibration has
// no cap: the study's five rows 52 times over are one fit, reported in full.
TEST(Messages, CalibrateTakesMoreThan256Records) {
  const fs::path dir = scratch();
  const std::string study = read_text(kSource + "/rules/calibration/ur5e_study_fea.csv");
  const std::string header = study.substr(0, study.find('\n') + 1);
  std::string many = header;
  for (int i = 0; i < 52; ++i) many += study.substr(header.size());
  write_text(dir / "many.csv", many);
  const Outcome r = sh(dir, "\"$STIFFIS\" calibrate many.csv --groups 1-3,4-6");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("records: 260 ("), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n260     "), std::string::npos) << r.out;  // the last record's row
}
