// The HeaveLab version (CMake's PROJECT_VERSION, as heavelab-cli --version) and the git revision
// of this build, from the header cmake/build_info.cmake writes at every build.
#pragma once

#include <QString>

namespace heavelab::ui {

QString buildVersion();
QString gitRevision();  // 12 hex digits, "-dirty" with uncommitted changes; "unknown" outside git

}  // namespace heavelab::ui
