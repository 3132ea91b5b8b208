#include "render/subprocess.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

extern char** environ;

namespace towr {

std::string FindProgram(const std::string& name) {
  if (name.empty()) return "";
  if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/local/bin:/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) dir = ".";
    const std::string candidate = dir + "/" + name;
    struct stat st;
    if (stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
        access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
  }
  return "";
}

namespace {

/// argv[0] resolved through PATH; "" with `error` set when there is none.
std::string ResolveProgram(const std::vector<std::string>& argv, std::string& error) {
  if (argv.empty()) {
    error = "no program given";
    return "";
  }
  const std::string program = FindProgram(argv[0]);
  if (program.empty()) error = "'" + argv[0] + "' not found in PATH";
  return program;
}

/// posix_spawn of `program` with `argv` and the file actions (destroyed here): 0 or an errno.
int Spawn(const std::string& program, const std::vector<std::string>& argv,
          posix_spawn_file_actions_t& actions, pid_t& pid) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int rc = posix_spawn(&pid, program.c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc;
}

}  // namespace

ProgramResult RunProgram(const std::vector<std::string>& argv) {
  ProgramResult result;
  const std::string program = ResolveProgram(argv, result.output);
  if (program.empty()) return result;
  int fds[2];
  if (pipe(fds) != 0) {
    result.output = std::string("pipe: ") + std::strerror(errno);
    return result;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  pid_t pid = 0;
  const int rc = Spawn(program, argv, actions, pid);
  close(fds[1]);
  if (rc != 0) {
    close(fds[0]);
    result.output = "cannot run '" + program + "': " + std::strerror(rc);
    return result;
  }
  result.started = true;
  char buf[4096];
  for (;;) {
    const ssize_t n = read(fds[0], buf, sizeof(buf));
    if (n > 0) {
      if (result.output.size() < (1u << 20)) result.output.append(buf, static_cast<size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

ProgramInput::ProgramInput(const std::vector<std::string>& argv) {
  const std::string program = ResolveProgram(argv, error_);
  if (program.empty()) return;
  char name[] = "/tmp/towr_cli_child_XXXXXX";
  const int out_fd = mkstemp(name);
  if (out_fd < 0) {
    error_ = std::string("cannot create a temporary file: ") + std::strerror(errno);
    return;
  }
  output_file_ = name;
  // A socket pair instead of a pipe: send(MSG_NOSIGNAL) reports a closed reader as an error
  // instead of raising SIGPIPE in this process.
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
    error_ = std::string("socketpair: ") + std::strerror(errno);
    close(out_fd);
    return;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, sv[1], 0);
  posix_spawn_file_actions_adddup2(&actions, out_fd, 1);
  posix_spawn_file_actions_adddup2(&actions, out_fd, 2);
  pid_t pid = 0;
  const int rc = Spawn(program, argv, actions, pid);
  close(sv[1]);
  close(out_fd);
  if (rc != 0) {
    close(sv[0]);
    error_ = "cannot run '" + program + "': " + std::strerror(rc);
    return;
  }
  pid_ = pid;
  input_fd_ = sv[0];
}

ProgramInput::~ProgramInput() {
  if (started() && !finished_) Finish();
  if (!output_file_.empty()) std::remove(output_file_.c_str());
}

bool ProgramInput::Write(const void* data, size_t size) {
  if (input_fd_ < 0) return false;
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = send(input_fd_, p, size, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      close(input_fd_);  // the program stopped reading: stop feeding it
      input_fd_ = -1;
      return false;
    }
    p += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

ProgramResult ProgramInput::Finish() {
  ProgramResult result;
  if (!started()) {
    result.output = error_;
    return result;
  }
  if (finished_) {
    result.output = "already finished";
    return result;
  }
  finished_ = true;
  if (input_fd_ >= 0) {
    close(input_fd_);
    input_fd_ = -1;
  }
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  result.started = true;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(output_file_, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  result.output = ss.str();
  return result;
}

}  // namespace towr
