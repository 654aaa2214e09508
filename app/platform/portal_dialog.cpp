#include "app/platform/portal_dialog.h"

#include <systemd/sd-bus.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <memory>

#include "app/platform/file_dialog.h"

namespace bm::platform {
namespace {

constexpr const char* kPortalName = "org.freedesktop.portal.Desktop";
constexpr const char* kPortalPath = "/org/freedesktop/portal/desktop";
constexpr const char* kChooser = "org.freedesktop.portal.FileChooser";
constexpr const char* kRequest = "org.freedesktop.portal.Request";
// Questions to the bus daemon itself (is there a portal?) answer in well under a millisecond;
// this only bounds a hung bus.
constexpr std::uint64_t kBusQueryTimeoutUs = 2'000'000;
// OpenFile / SaveFile return as soon as the portal has put the dialog up; the first call may
// start the portal service (D-Bus activation), which can take a few seconds.
constexpr std::uint64_t kOpenCallTimeoutUs = 30'000'000;
// Messages handled per poll at most, so a flood on the bus cannot hold up a frame.
constexpr int kMaxMessagesPerPoll = 64;

struct BusClose {
  void operator()(sd_bus* b) const { sd_bus_flush_close_unref(b); }
};
struct MessageUnref {
  void operator()(sd_bus_message* m) const { sd_bus_message_unref(m); }
};
using Bus = std::unique_ptr<sd_bus, BusClose>;
using Message = std::unique_ptr<sd_bus_message, MessageUnref>;

std::string errnoText(int r) { return std::strerror(r < 0 ? -r : r); }

// Is a portal running, or can the bus start one? Two questions to the bus daemon.
bool portalOnBus(sd_bus* bus, std::string& why) {
  for (const char* method : {"NameHasOwner", "ListActivatableNames"}) {
    sd_bus_message* call = nullptr;
    int r = sd_bus_message_new_method_call(bus, &call, "org.freedesktop.DBus", "/org/freedesktop/DBus",
                                           "org.freedesktop.DBus", method);
    Message owned(call);
    if (r >= 0 && std::strcmp(method, "NameHasOwner") == 0) r = sd_bus_message_append(call, "s", kPortalName);
    sd_bus_error error = SD_BUS_ERROR_NULL;
    sd_bus_message* reply = nullptr;
    if (r >= 0) r = sd_bus_call(bus, call, kBusQueryTimeoutUs, &error, &reply);
    Message ownedReply(reply);
    sd_bus_error_free(&error);
    if (r < 0) {
      why = std::string("the session bus did not answer ") + method + ": " + errnoText(r);
      return false;
    }
    if (std::strcmp(method, "NameHasOwner") == 0) {
      int has = 0;
      if (sd_bus_message_read(reply, "b", &has) >= 0 && has) return true;
      continue;
    }
    char** names = nullptr;
    if (sd_bus_message_read_strv(reply, &names) < 0) break;
    bool found = false;
    for (char** n = names; n && *n; ++n) {
      found |= std::strcmp(*n, kPortalName) == 0;
      std::free(*n);
    }
    std::free(names);
    if (found) return true;
  }
  why = "no desktop portal on the session bus";
  return false;
}

int appendFilter(sd_bus_message* m, const FileFilter& f) {
  int r = sd_bus_message_open_container(m, 'r', "sa(us)");
  if (r >= 0) r = sd_bus_message_append_basic(m, 's', f.name.c_str());
  if (r >= 0) r = sd_bus_message_open_container(m, 'a', "(us)");
  for (const std::string& p : f.patterns)
    if (r >= 0) r = sd_bus_message_append(m, "(us)", 0u, p.c_str());  // 0: a glob (1 would be a MIME type)
  if (r >= 0) r = sd_bus_message_close_container(m);
  if (r >= 0) r = sd_bus_message_close_container(m);
  return r;
}

// The options dictionary (a{sv}) of OpenFile / SaveFile.
int appendOptions(sd_bus_message* m, const FileDialogRequest& q, const std::string& token) {
  int r = sd_bus_message_open_container(m, 'a', "{sv}");
  if (r >= 0) r = sd_bus_message_append(m, "{sv}", "handle_token", "s", token.c_str());
  if (r >= 0) r = sd_bus_message_append(m, "{sv}", "modal", "b", 1);
  if (r >= 0 && !q.acceptLabel.empty()) r = sd_bus_message_append(m, "{sv}", "accept_label", "s", q.acceptLabel.c_str());
  if (r >= 0 && q.save && !q.name.empty()) r = sd_bus_message_append(m, "{sv}", "current_name", "s", q.name.c_str());
  if (r >= 0 && !q.folder.empty()) {  // a byte string with its terminating NUL, as the portal wants
    const std::string& f = q.folder.native();
    r = sd_bus_message_open_container(m, 'e', "sv");
    if (r >= 0) r = sd_bus_message_append_basic(m, 's', "current_folder");
    if (r >= 0) r = sd_bus_message_open_container(m, 'v', "ay");
    if (r >= 0) r = sd_bus_message_append_array(m, 'y', f.c_str(), f.size() + 1);
    if (r >= 0) r = sd_bus_message_close_container(m);
    if (r >= 0) r = sd_bus_message_close_container(m);
  }
  if (r >= 0 && !q.filters.empty()) {
    r = sd_bus_message_open_container(m, 'e', "sv");
    if (r >= 0) r = sd_bus_message_append_basic(m, 's', "filters");
    if (r >= 0) r = sd_bus_message_open_container(m, 'v', "a(sa(us))");
    if (r >= 0) r = sd_bus_message_open_container(m, 'a', "(sa(us))");
    for (const FileFilter& f : q.filters)
      if (r >= 0) r = appendFilter(m, f);
    for (int i = 0; i < 3 && r >= 0; ++i) r = sd_bus_message_close_container(m);
    if (r >= 0) r = sd_bus_message_open_container(m, 'e', "sv");
    if (r >= 0) r = sd_bus_message_append_basic(m, 's', "current_filter");
    if (r >= 0) r = sd_bus_message_open_container(m, 'v', "(sa(us))");
    if (r >= 0) r = appendFilter(m, q.filters.front());
    for (int i = 0; i < 2 && r >= 0; ++i) r = sd_bus_message_close_container(m);
  }
  if (r >= 0) r = sd_bus_message_close_container(m);
  return r;
}

std::string uniqueToken() {
  static std::atomic<unsigned> counter{0};
  return "beastmaster_" + std::to_string(::getpid()) + "_" + std::to_string(++counter);
}

}  // namespace

std::string portalRequestPath(const std::string& uniqueName, const std::string& token) {
  std::string sender = uniqueName.empty() || uniqueName[0] != ':' ? uniqueName : uniqueName.substr(1);
  for (char& c : sender)
    if (c == '.') c = '_';
  return std::string(kPortalPath) + "/request/" + sender + "/" + token;
}

std::optional<std::filesystem::path> pathFromFileUri(const std::string& uri, std::string& error) {
  const std::string scheme = "file://";
  if (uri.compare(0, scheme.size(), scheme) != 0) {
    error = "not a local file: " + uri;
    return std::nullopt;
  }
  std::string rest = uri.substr(scheme.size());
  std::size_t slash = rest.find('/');
  std::string host = rest.substr(0, slash);
  if (slash == std::string::npos || (!host.empty() && host != "localhost")) {
    error = "not a file on this computer: " + uri;
    return std::nullopt;
  }
  std::string path;
  auto hex = [](char c) { return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1; };
  for (std::size_t i = slash; i < rest.size(); ++i) {
    if (rest[i] != '%') {
      path += rest[i];
      continue;
    }
    int hi = i + 2 < rest.size() ? hex(rest[i + 1]) : -1, lo = i + 2 < rest.size() ? hex(rest[i + 2]) : -1;
    if (hi < 0 || lo < 0 || (hi == 0 && lo == 0)) {
      error = "a bad %-escape in " + uri;
      return std::nullopt;
    }
    path += char(hi * 16 + lo);
    i += 2;
  }
  return std::filesystem::path(path).lexically_normal();
}

namespace {

class PortalDialog : public FileDialog {
 public:
  explicit PortalDialog(Bus bus) : bus_(std::move(bus)) {}
  ~PortalDialog() override;
  bool begin(const FileDialogRequest& q, std::string& why);
  DialogOutcome poll() override;
  std::string backend() const override { return "the desktop portal"; }

 private:
  static int onReply(sd_bus_message* m, void* self, sd_bus_error*);
  static int onResponse(sd_bus_message* m, void* self, sd_bus_error*);
  static int onOwnerChanged(sd_bus_message* m, void* self, sd_bus_error*);
  void finish(DialogState s, std::string error = {}, std::filesystem::path path = {});
  bool listen(const std::string& path);

  Bus bus_;
  sd_bus_slot* call_ = nullptr;
  sd_bus_slot* response_ = nullptr;
  sd_bus_slot* responseOther_ = nullptr;  // an older portal's own handle path
  sd_bus_slot* owner_ = nullptr;
  std::string handle_;  // the request object once the portal said which
  DialogOutcome outcome_;
};

bool PortalDialog::listen(const std::string& path) {
  sd_bus_slot*& slot = response_ ? responseOther_ : response_;
  return sd_bus_match_signal(bus_.get(), &slot, kPortalName, path.c_str(), kRequest, "Response", onResponse, this) >= 0;
}

bool PortalDialog::begin(const FileDialogRequest& q, std::string& why) {
  const char* unique = nullptr;
  int r = sd_bus_get_unique_name(bus_.get(), &unique);
  if (r < 0) {
    why = "the session bus gave no name: " + errnoText(r);
    return false;
  }
  const std::string token = uniqueToken();
  handle_ = portalRequestPath(unique, token);
  // The portal may quit (or crash) with the dialog open: then no Response ever comes.
  const std::string owner = std::string("type='signal',sender='org.freedesktop.DBus',path='/org/freedesktop/DBus',"
                                        "interface='org.freedesktop.DBus',member='NameOwnerChanged',arg0='") +
                            kPortalName + "'";
  if (!listen(handle_) || sd_bus_add_match(bus_.get(), &owner_, owner.c_str(), onOwnerChanged, this) < 0) {
    why = "cannot listen for the portal's answer";
    return false;
  }
  sd_bus_message* call = nullptr;
  r = sd_bus_message_new_method_call(bus_.get(), &call, kPortalName, kPortalPath, kChooser, q.save ? "SaveFile" : "OpenFile");
  Message owned(call);
  char parent[32] = "";
  if (q.parentWindow) std::snprintf(parent, sizeof parent, "x11:%lx", q.parentWindow);
  if (r >= 0) r = sd_bus_message_append(call, "ss", parent, q.title.c_str());
  if (r >= 0) r = appendOptions(call, q, token);
  if (r >= 0) r = sd_bus_call_async(bus_.get(), &call_, call, onReply, this, kOpenCallTimeoutUs);
  if (r < 0) {
    why = "cannot ask the desktop portal for a file dialog: " + errnoText(r);  // e.g. a name that is not UTF-8
    return false;
  }
  return true;
}

int PortalDialog::onReply(sd_bus_message* m, void* self, sd_bus_error*) {
  auto* d = static_cast<PortalDialog*>(self);
  if (sd_bus_message_is_method_error(m, nullptr)) {
    const sd_bus_error* e = sd_bus_message_get_error(m);
    d->finish(DialogState::Failed, std::string("the desktop portal has no file dialog here: ") +
                                       (e && e->message ? e->message : e && e->name ? e->name : "an error"));
    return 0;
  }
  const char* handle = nullptr;
  if (sd_bus_message_read(m, "o", &handle) < 0 || !handle) {
    d->finish(DialogState::Failed, "the desktop portal answered without a request handle");
    return 0;
  }
  if (d->handle_ != handle) {  // portals before 0.9 choose their own path: listen there too
    d->handle_ = handle;
    if (!d->responseOther_ && !d->listen(handle)) d->finish(DialogState::Failed, "cannot listen for the portal's answer");
  }
  return 0;
}

// Reads Response(u code, a{sv} results): the code and the first of results["uris"], if any.
int readResponse(sd_bus_message* m, std::uint32_t& code, std::optional<std::string>& firstUri) {
  int r = sd_bus_message_read(m, "u", &code);
  if (r >= 0) r = sd_bus_message_enter_container(m, 'a', "{sv}");
  while (r >= 0 && (r = sd_bus_message_enter_container(m, 'e', "sv")) > 0) {
    const char* key = nullptr;
    const char* contents = nullptr;
    r = sd_bus_message_read(m, "s", &key);
    if (r >= 0) r = sd_bus_message_peek_type(m, nullptr, &contents);
    if (r >= 0 && std::strcmp(key, "uris") == 0 && contents && std::strcmp(contents, "as") == 0) {
      char** uris = nullptr;
      r = sd_bus_message_enter_container(m, 'v', "as");
      if (r >= 0) r = sd_bus_message_read_strv(m, &uris);
      if (r >= 0) r = sd_bus_message_exit_container(m);
      for (char** u = uris; u && *u; ++u) {
        if (!firstUri) firstUri = *u;
        std::free(*u);
      }
      std::free(uris);
    } else if (r >= 0) {
      r = sd_bus_message_skip(m, "v");
    }
    if (r >= 0) r = sd_bus_message_exit_container(m);
  }
  return r;
}

int PortalDialog::onResponse(sd_bus_message* m, void* self, sd_bus_error*) {
  auto* d = static_cast<PortalDialog*>(self);
  std::uint32_t code = 2;
  std::optional<std::string> uri;
  if (int r = readResponse(m, code, uri); r < 0) {
    d->finish(DialogState::Failed, "the desktop portal's answer could not be read: " + errnoText(r));
  } else if (code != 0) {
    d->finish(DialogState::Cancelled);  // 1: cancelled; 2: ended some other way (its window closed)
  } else if (!uri) {
    d->finish(DialogState::Failed, "the desktop portal answered with no file");
  } else {
    std::string error;
    std::optional<std::filesystem::path> p = pathFromFileUri(*uri, error);
    if (p) d->finish(DialogState::Chosen, {}, *p);
    else d->finish(DialogState::Failed, error);
  }
  return 0;
}

int PortalDialog::onOwnerChanged(sd_bus_message* m, void* self, sd_bus_error*) {
  const char *name = nullptr, *from = nullptr, *to = nullptr;
  if (sd_bus_message_read(m, "sss", &name, &from, &to) >= 0 && to && !*to)
    static_cast<PortalDialog*>(self)->finish(DialogState::Failed, "the desktop portal quit before answering");
  return 0;
}

void PortalDialog::finish(DialogState s, std::string error, std::filesystem::path path) {
  if (outcome_.state != DialogState::Pending) return;
  outcome_.state = s;
  outcome_.error = std::move(error);
  outcome_.path = std::move(path);
}

DialogOutcome PortalDialog::poll() {
  for (int i = 0; i < kMaxMessagesPerPoll && outcome_.state == DialogState::Pending; ++i) {
    int r = sd_bus_process(bus_.get(), nullptr);
    if (r < 0) finish(DialogState::Failed, "the session bus connection broke: " + errnoText(r));
    if (r <= 0) break;
  }
  return outcome_;
}

PortalDialog::~PortalDialog() {
  // Still open: ask the portal to close it (Request.Close, no answer awaited).
  if (outcome_.state == DialogState::Pending && call_) {
    sd_bus_message* close = nullptr;
    if (sd_bus_message_new_method_call(bus_.get(), &close, kPortalName, handle_.c_str(), kRequest, "Close") >= 0) {
      sd_bus_message_set_expect_reply(close, 0);
      sd_bus_send(bus_.get(), close, nullptr);
    }
    sd_bus_message_unref(close);
  }
  for (sd_bus_slot* s : {call_, response_, responseOther_, owner_}) sd_bus_slot_unref(s);
}

class PortalBackend : public FileDialogBackend {
 public:
  std::string name() const override { return "the desktop portal"; }
  std::unique_ptr<FileDialog> start(const FileDialogRequest& q, std::string& why) const override {
    sd_bus* raw = nullptr;
    int r = sd_bus_open_user(&raw);
    Bus bus(raw);
    if (r < 0) {
      why = "no session bus: " + errnoText(r);
      return nullptr;
    }
    if (!portalOnBus(bus.get(), why)) return nullptr;
    auto d = std::make_unique<PortalDialog>(std::move(bus));
    if (!d->begin(q, why)) return nullptr;
    return d;
  }
};

}  // namespace

std::unique_ptr<FileDialogBackend> portalBackend() { return std::make_unique<PortalBackend>(); }

}  // namespace bm::platform
