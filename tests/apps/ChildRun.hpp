#pragma once
/// \file ChildRun.hpp
/// Start the floesph executable as a child process that the test can signal and wait for
/// (FloesphRunner.hpp's runFloesph waits at once), optionally under a file-size limit.

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#ifndef FLOESPH_EXE
#error "FLOESPH_EXE must name the floesph executable"
#endif

namespace floe::test {

class ChildRun {
  public:
    /// Runs `FLOESPH_EXE args` with stdout and stderr into `log`. `fileSizeLimit` > 0: the
    /// child's RLIMIT_FSIZE in bytes (a full disk as far as any one file is concerned).
    ChildRun(const std::string& args, const std::filesystem::path& log, long fileSizeLimit = 0) {
        const std::string cmd =
            "exec " + std::string(FLOESPH_EXE) + " " + args + " > '" + log.string() + "' 2>&1";
        pid_ = fork();
        if (pid_ == 0) {
            if (fileSizeLimit > 0) {
                const rlimit lim{static_cast<rlim_t>(fileSizeLimit),
                                 static_cast<rlim_t>(fileSizeLimit)};
                setrlimit(RLIMIT_FSIZE, &lim);
            }
            execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
            _exit(127);
        }
    }
    ChildRun(const ChildRun&) = delete;
    ChildRun& operator=(const ChildRun&) = delete;
    /// A child still running when the test gives up is killed, not left behind.
    ~ChildRun() {
        if (pid_ > 0 && !done_) {
            kill(pid_, SIGKILL);
            waitpid(pid_, &status_, 0);
        }
    }

    bool started() const { return pid_ > 0; }
    void signal(int sig) const { kill(pid_, sig); }

    /// Wait for the child to end (at most `limit`); false if it is still running.
    bool wait(std::chrono::seconds limit = std::chrono::seconds(120)) {
        const auto until = std::chrono::steady_clock::now() + limit;
        while (!done_) {
            const pid_t r = waitpid(pid_, &status_, WNOHANG);
            if (r == pid_)
                done_ = true;
            else if (std::chrono::steady_clock::now() > until)
                return false;
            else
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        return true;
    }
    /// The exit code, or -1 if the child was killed by a signal.
    int exitCode() const { return done_ && WIFEXITED(status_) ? WEXITSTATUS(status_) : -1; }
    /// The signal that killed the child, or 0.
    int killedBy() const { return done_ && WIFSIGNALED(status_) ? WTERMSIG(status_) : 0; }
    bool running() {
        if (done_) return false;
        if (waitpid(pid_, &status_, WNOHANG) == pid_) done_ = true;
        return !done_;
    }

  private:
    pid_t pid_ = -1;
    int status_ = 0;
    bool done_ = false;
};

/// Wait until `file` exists (true) or the child has ended or `limit` has passed (false).
inline bool waitForFile(const std::filesystem::path& file, ChildRun& child,
                        std::chrono::seconds limit = std::chrono::seconds(120)) {
    const auto until = std::chrono::steady_clock::now() + limit;
    while (!std::filesystem::exists(file)) {
        if (!child.running() || std::chrono::steady_clock::now() > until) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return true;
}

} // namespace floe::test
