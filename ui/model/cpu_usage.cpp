#include "model/cpu_usage.hpp"

#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QString>
#include <charconv>

namespace rrw::ui {
namespace {

double ticksToMs(long long ticks) {
  static const long perSecond = sysconf(_SC_CLK_TCK);
  return 1e3 * static_cast<double>(ticks) / static_cast<double>(perSecond > 0 ? perSecond : 100);
}

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

std::optional<double> statMs(const QString& path) {
  const QByteArray text = readAll(path);
  const auto ticks =
      statTicks(std::string_view(text.constData(), static_cast<std::size_t>(text.size())));
  return ticks ? std::optional<double>(ticksToMs(*ticks)) : std::nullopt;
}

// The X server serving $DISPLAY (":99" for xvfb-run's first server): a process called Xvfb or
// Xorg with that display among its arguments. Several helpers may each run an Xvfb.
std::optional<QString> xServerStat() {
  const QByteArray display = qgetenv("DISPLAY");
  if (display.isEmpty()) return std::nullopt;
  const QByteArray number = display.mid(display.indexOf(':')).split('.').first();
  const QDir proc(QStringLiteral("/proc"));
  for (const QString& pid : proc.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
    if (!pid.front().isDigit()) continue;
    const QByteArray comm = readAll(proc.filePath(pid + QStringLiteral("/comm"))).trimmed();
    if (comm != "Xvfb" && comm != "Xorg") continue;
    const QList<QByteArray> args =
        readAll(proc.filePath(pid + QStringLiteral("/cmdline"))).split('\0');
    if (args.contains(number)) return proc.filePath(pid + QStringLiteral("/stat"));
  }
  return std::nullopt;
}

}  // namespace

std::optional<long long> statTicks(std::string_view line) {
  const auto close = line.rfind(')');
  if (close == std::string_view::npos) return std::nullopt;
  // After ") ": field 3 (state) is the first; utime and stime are fields 14 and 15.
  std::string_view rest = line.substr(close + 1);
  long long sum = 0;
  for (int field = 3; field <= 15; ++field) {
    const auto start = rest.find_first_not_of(' ');
    if (start == std::string_view::npos) return std::nullopt;
    rest = rest.substr(start);
    const auto end = std::min(rest.find(' '), rest.size());
    if (field >= 14) {
      long long v = 0;
      const auto r = std::from_chars(rest.data(), rest.data() + end, v);
      if (r.ec != std::errc() || r.ptr != rest.data() + end) return std::nullopt;
      sum += v;
    }
    rest = rest.substr(end);
  }
  return sum;
}

CpuTimes readCpuTimes() {
  CpuTimes t;
  const QString self = QString::number(getpid());
  const QDir tasks(QStringLiteral("/proc/self/task"));
  for (const QString& tid : tasks.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
    const auto ms = statMs(tasks.filePath(tid + QStringLiteral("/stat")));
    if (!ms) continue;  // the thread ended meanwhile
    const QByteArray comm = readAll(tasks.filePath(tid + QStringLiteral("/comm"))).trimmed();
    if (tid == self)
      t.mainMs += *ms;
    else if (comm == "rrw-render")
      t.renderMs += *ms;
    else if (comm.startsWith("llvmpipe"))
      t.llvmpipeMs += *ms;
    else
      t.otherMs += *ms;
  }
  if (const auto x = xServerStat()) t.xServerMs = statMs(*x);
  return t;
}

CpuTimes operator-(const CpuTimes& later, const CpuTimes& earlier) {
  CpuTimes d;
  d.mainMs = later.mainMs - earlier.mainMs;
  d.renderMs = later.renderMs - earlier.renderMs;
  d.llvmpipeMs = later.llvmpipeMs - earlier.llvmpipeMs;
  d.otherMs = later.otherMs - earlier.otherMs;
  if (later.xServerMs && earlier.xServerMs) d.xServerMs = *later.xServerMs - *earlier.xServerMs;
  return d;
}

}  // namespace rrw::ui
