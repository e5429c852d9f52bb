#include "import_limits_settings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <QSettings>

namespace isoskin::ui {

namespace {

constexpr double kMiB = 1048576.0;

// The number stored at `key` when it lies within [low, high]; else a warning and false.
bool storedNumber(const QSettings& s, const char* key, double low, double high, double& value) {
  if (!s.contains(key)) return false;
  const QString text = s.value(key).toString();
  bool ok = false;
  value = text.toDouble(&ok);
  if (ok && value >= low && value <= high) return true;
  std::fprintf(stderr,
               "isoskin: setting %s = '%s' is not a number from %.10g to %.10g: the default used\n",
               key, text.toLocal8Bit().constData(), low, high);
  return false;
}

}  // namespace

ImportLimits storedImportLimits() {
  const QSettings s;
  ImportLimits limits;
  double value = 0.0;
  if (storedNumber(s, "import/memoryMiB", kMinImportMiB, kMaxImportMiB, value))
    limits.memoryBytes = static_cast<uint64_t>(value * kMiB);
  if (storedNumber(s, "import/seconds", kMinImportSeconds, kMaxImportSeconds, value))
    limits.setSeconds(value);
  return limits;
}

void storeImportLimits(const ImportLimits& limits) {
  QSettings s;
  s.setValue("import/memoryMiB", importMiB(limits));
  s.setValue("import/seconds", limits.cpuSeconds);
}

int importMiB(const ImportLimits& limits) {
  const double mib = std::round(static_cast<double>(limits.memoryBytes) / kMiB);
  return static_cast<int>(std::clamp(mib, double(kMinImportMiB), double(kMaxImportMiB)));
}

}  // namespace isoskin::ui
