// conformance/runner_proc.cpp — runs a case program (conf_ours, conf_ref under some environment)
// as its own process, with a timeout, and survives its crashes: after a crash or a hang the
// program is restarted on the cases it has not rendered yet, leaving out the one it died in
// (named by the harness's running.txt).
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "runner_common.h"

extern char** environ;

namespace confrun {
namespace fs = std::filesystem;

namespace {

std::vector<std::string> splitTabs(const std::string& line) {
  std::vector<std::string> out;
  size_t start = 0;
  for (;;) {
    const size_t tab = line.find('\t', start);
    out.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
    if (tab == std::string::npos) return out;
    start = tab + 1;
  }
}

// NAME \t TAGS \t W \t H [\t KEY=VALUE]...
bool parseCaseLine(const std::string& line, CaseInfo& c) {
  const std::vector<std::string> f = splitTabs(line);
  if (f.size() < 4 || f[0].empty()) return false;
  c = CaseInfo{};
  c.name = f[0];
  c.tags = f[1];
  try {
    c.width = std::stoi(f[2]);
    c.height = std::stoi(f[3]);
  } catch (...) {
    return false;
  }
  for (size_t i = 4; i < f.size(); ++i) {
    const size_t eq = f[i].find('=');
    if (eq == std::string::npos) return false;
    c.values.emplace_back(f[i].substr(0, eq), f[i].substr(eq + 1));
  }
  return true;
}

std::vector<CaseInfo> readCaseLines(const std::string& path) {
  std::vector<CaseInfo> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    CaseInfo c;
    if (parseCaseLine(line, c)) out.push_back(std::move(c));
  }
  return out;
}

std::string readFirstLine(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

void appendText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::app);
  out << text;
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

}  // namespace

ProcStatus runProcess(const std::string& exe, const std::vector<std::string>& args, const Env& env,
                      const std::string& stdoutPath, const std::string& stderrPath, int timeoutSeconds,
                      const std::string& progressPath) {
  ProcStatus st;
  // Everything the child needs is built before fork: after it, only async-signal-safe calls
  // (the runner runs several sides from threads).
  std::vector<std::string> envStrings;
  for (char** e = environ; *e; ++e) {
    const std::string kv = *e;
    const std::string key = kv.substr(0, kv.find('='));
    bool overridden = false;
    for (const auto& [k, v] : env) overridden |= k == key;
    if (!overridden) envStrings.push_back(kv);
  }
  for (const auto& [k, v] : env) envStrings.push_back(k + "=" + v);
  std::vector<char*> envp, argv;
  for (auto& s : envStrings) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::vector<std::string> argStrings{exe};
  argStrings.insert(argStrings.end(), args.begin(), args.end());
  for (auto& s : argStrings) argv.push_back(s.data());
  argv.push_back(nullptr);

  const int outFd = ::open(stdoutPath.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  const int errFd = stderrPath == stdoutPath
                        ? outFd
                        : ::open(stderrPath.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (outFd < 0 || errFd < 0) {
    st.how = "cannot open " + stdoutPath;
    if (outFd >= 0) ::close(outFd);
    if (errFd >= 0 && errFd != outFd) ::close(errFd);
    return st;
  }
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(outFd, 1);
    ::dup2(errFd, 2);
    const int nullFd = ::open("/dev/null", O_RDONLY);
    if (nullFd >= 0) ::dup2(nullFd, 0);
    ::execve(exe.c_str(), argv.data(), envp.data());
    static const char msg[] = "conf_runner: exec failed\n";
    [[maybe_unused]] ssize_t ignored = ::write(2, msg, sizeof msg - 1);
    ::_exit(127);
  }
  ::close(outFd);
  if (errFd != outFd) ::close(errFd);
  if (pid < 0) {
    st.how = std::string("fork failed: ") + std::strerror(errno);
    return st;
  }
  st.started = true;

  // The timeout is per case: whenever the progress file (the harness's running.txt) names a new
  // case, the clock restarts, so a slow run is not blamed on whichever case happens to be last.
  auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeoutSeconds);
  std::string progress;
  int status = 0;
  for (;;) {
    if (!progressPath.empty()) {
      std::string now = readFirstLine(progressPath);
      if (now != progress) {
        progress = std::move(now);
        deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeoutSeconds);
      }
    }
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) {
      st.how = std::string("waitpid failed: ") + std::strerror(errno);
      return st;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);  // our own child, by its id
      ::waitpid(pid, &status, 0);
      st.how = "timeout: " + std::to_string(timeoutSeconds) + " s in one case";
      return st;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (WIFEXITED(status)) {
    st.ok = WEXITSTATUS(status) == 0;
    st.how = "exit " + std::to_string(WEXITSTATUS(status));
    if (WEXITSTATUS(status) == 127) st.how += " (could not start " + exe + "?)";
  } else if (WIFSIGNALED(status)) {
    st.how = "signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
  } else {
    st.how = "status " + std::to_string(status);
  }
  return st;
}

void runSide(SideRun& side, const std::vector<std::string>& only, int timeoutSeconds) {
  std::error_code ec;
  fs::remove_all(side.dir, ec);
  fs::create_directories(side.dir, ec);
  if (ec) {
    side.problems.push_back("cannot create " + side.dir + ": " + ec.message());
    return;
  }
  const std::string log = side.dir + "/log.txt";
  const std::string listPath = side.dir + "/list.txt";

  // The whole list, filtered here: a name the other side lacks must not make this side refuse.
  appendText(log, "== " + side.exe + " --list\n");
  const ProcStatus ls = runProcess(side.exe, {"--list"}, side.env, listPath, log, timeoutSeconds);
  if (!ls.ok) {
    side.problems.push_back("`" + side.exe + " --list` failed: " + ls.how + " (see " + log + ")");
    return;
  }
  std::vector<CaseInfo> all = readCaseLines(listPath);
  const std::set<std::string> wanted(only.begin(), only.end());
  for (auto& c : all)
    if (wanted.empty() || wanted.count(c.name)) side.listed.push_back(c);

  bool filtered = !wanted.empty();
  for (int run = 0;; ++run) {
    std::vector<std::string> remaining;
    for (const auto& c : side.listed)
      if (!side.done.count(c.name) && !side.crashed.count(c.name)) remaining.push_back(c.name);
    if (remaining.empty()) break;

    std::vector<std::string> args{side.dir};
    if (filtered) args.insert(args.end(), {"--only", join(remaining, ",")});
    const std::string running = side.dir + "/running.txt";
    fs::remove(running, ec);
    std::string envText;
    for (const auto& [k, v] : side.env) envText += k + "=" + v + " ";
    appendText(log, "== " + envText + side.exe + " " + side.dir +
                        (filtered ? " --only (" + std::to_string(remaining.size()) + " cases)" : "") + "\n");
    const ProcStatus st = runProcess(side.exe, args, side.env, log, log, timeoutSeconds, running);
    for (auto& c : readCaseLines(side.dir + "/cases.tsv")) side.done[c.name] = c;
    if (st.ok) break;  // anything still unrendered shows up as missing

    appendText(log, "== died: " + st.how + "\n");
    const std::string in = readFirstLine(running);
    bool known = false;
    for (const auto& n : remaining) known |= n == in;
    if (!known || side.done.count(in)) {
      // Died outside any case (start-up, or after the last one): nothing to skip, so stop.
      std::string what = "`" + side.exe + "` died outside a case: " + st.how + " (see " + log + ")";
      side.problems.push_back(what);
      for (const auto& n : remaining)
        if (!side.done.count(n)) side.crashed[n] = "not rendered: the program died before it (" + st.how + ")";
      break;
    }
    side.crashed[in] = st.how;
    ++side.restarts;
    filtered = true;
  }

  // One cases.tsv for all the restarts, in registration order, so the directory reads as one run.
  {
    std::ofstream out(side.dir + "/cases.tsv", std::ios::trunc);
    for (const auto& l : side.listed) {
      auto it = side.done.find(l.name);
      if (it == side.done.end()) continue;
      const CaseInfo& c = it->second;
      out << c.name << '\t' << c.tags << '\t' << c.width << '\t' << c.height;
      for (const auto& [k, v] : c.values) out << '\t' << k << '=' << v;
      out << '\n';
    }
  }

  std::ifstream info(side.dir + "/info.txt");
  std::string line;
  while (std::getline(info, line)) {
    const size_t eq = line.find('=');
    if (eq == std::string::npos)
      side.info[line] = std::nullopt;
    else
      side.info[line.substr(0, eq)] = line.substr(eq + 1);
  }
}

}  // namespace confrun
