// command_run.h - runs one of the project's programs as a user would, capturing its exit status and output.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace hot::test {

struct CommandRun {
    int status; ///< exit status, -1 when the program did not exit normally
    std::string out, err;
};

// Runs `exe` with `args` (already shell-quoted), stdout and stderr captured
// through files in `work`.
inline CommandRun runCommand(const std::string &exe, const std::string &args, const std::filesystem::path &work)
{
    const std::filesystem::path out = work / "stdout.txt", err = work / "stderr.txt";
    const std::string command = "'" + exe + "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "'";
    const int raw = std::system(command.c_str());
    auto slurp = [](const std::filesystem::path &p) {
        std::ifstream in(p);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    };
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

} // namespace hot::test
