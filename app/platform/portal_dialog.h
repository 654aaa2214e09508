// The XDG desktop portal's file chooser (org.freedesktop.portal.FileChooser on the session
// bus, through sd-bus): OpenFile or SaveFile returns a request handle at once, and the answer
// comes later as that request's Response signal (0 chosen, with "uris"; 1 cancelled; 2 ended
// otherwise). The editor polls; nothing here waits on the portal. The portal shows the
// desktop's own dialog (GNOME's, KDE's, ...), also for a sandboxed or remote session.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace bm::platform {

// Where the portal will put the Response of our request: its documented handle path,
// /org/freedesktop/portal/desktop/request/SENDER/TOKEN, with the unique name's ':' dropped and
// '.' made '_' (":1.42" -> "1_42"). We listen there before calling, so no answer is missed.
std::string portalRequestPath(const std::string& uniqueName, const std::string& token);

// A local path from a file:// URI ("file:///home/a/My%20Creature.obj"), percent-escapes
// decoded; nullopt with `error` for another scheme or host, or a bad escape.
std::optional<std::filesystem::path> pathFromFileUri(const std::string& uri, std::string& error);

}  // namespace bm::platform
