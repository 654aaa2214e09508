#!/usr/bin/python3
"""A stand-in for the XDG desktop portal's file chooser, on a private session bus, written with
GLib's D-Bus (GDBus), not the sd-bus the editor uses. Run it under dbus-run-session; it owns
org.freedesktop.portal.Desktop, then runs the command given (the portal tests) with
FAKE_PORTAL_DIR set, and exits with that command's status.

Per request it reads FAKE_PORTAL_DIR/next.json, written by the test:
  {"reply": "handle" | "other-handle" | "error" | "quit", "code": 0, "uris": [...], "delay": 0.2}
  handle:       answer with the documented request path, then Response(code, {"uris": uris})
                after `delay` seconds, sent to the caller as the real portal does;
  other-handle: the same on a path of its own choosing (portals before 0.9);
  error:        no file chooser here (org.freedesktop.DBus.Error.UnknownMethod);
  quit:         the handle, then the portal leaves the bus without answering and comes back.
and writes what it was asked to FAKE_PORTAL_DIR/request.json; Request.Close on a request
appends its path to FAKE_PORTAL_DIR/closed.txt.
usage: dbus-run-session -- fake_portal.py COMMAND [ARGS...]
"""
import json
import os
import subprocess
import sys
import tempfile

from gi.repository import Gio, GLib

NAME = "org.freedesktop.portal.Desktop"
PATH = "/org/freedesktop/portal/desktop"
CHOOSER_XML = """<node><interface name="org.freedesktop.portal.FileChooser">
  <method name="OpenFile"><arg type="s" direction="in"/><arg type="s" direction="in"/>
    <arg type="a{sv}" direction="in"/><arg type="o" direction="out"/></method>
  <method name="SaveFile"><arg type="s" direction="in"/><arg type="s" direction="in"/>
    <arg type="a{sv}" direction="in"/><arg type="o" direction="out"/></method>
  <property name="version" type="u" access="read"/>
</interface></node>"""
REQUEST_XML = """<node><interface name="org.freedesktop.portal.Request">
  <method name="Close"/>
  <signal name="Response"><arg type="u"/><arg type="a{sv}"/></signal>
</interface></node>"""

state = {"dir": tempfile.mkdtemp(prefix="fake_portal_"), "registered": []}
bus = Gio.bus_get_sync(Gio.BusType.SESSION, None)
chooser_info = Gio.DBusNodeInfo.new_for_xml(CHOOSER_XML).interfaces[0]
request_info = Gio.DBusNodeInfo.new_for_xml(REQUEST_XML).interfaces[0]


def call_bus(method, *args):
    signature = "(" + "s" * len(args) + ("u" if method == "RequestName" else "") + ")"
    params = args + ((4,) if method == "RequestName" else ())  # 4: do not queue
    bus.call_sync("org.freedesktop.DBus", "/org/freedesktop/DBus", "org.freedesktop.DBus", method,
                  GLib.Variant(signature, params), None, Gio.DBusCallFlags.NONE, -1, None)


def plain(value):
    """Options as JSON: byte strings as text plus whether they end in NUL."""
    if isinstance(value, list) and value and all(isinstance(b, int) for b in value):
        raw = bytes(value)
        return {"bytes": raw.rstrip(b"\0").decode("utf-8", "replace"), "nul": raw.endswith(b"\0")}
    if isinstance(value, tuple):
        return [plain(v) for v in value]
    if isinstance(value, list):
        return [plain(v) for v in value]
    return value


def on_request_call(conn, sender, path, iface, method, params, invocation):
    with open(os.path.join(state["dir"], "closed.txt"), "a") as f:
        f.write(path + "\n")
    invocation.return_value(None)


def respond(sender, path, code, uris):
    results = {"uris": GLib.Variant("as", uris)} if code == 0 else {}
    bus.emit_signal(sender, path, "org.freedesktop.portal.Request", "Response",
                    GLib.Variant("(ua{sv})", (code, results)))
    return False


def leave_and_come_back():
    call_bus("ReleaseName", NAME)
    GLib.timeout_add(100, lambda: call_bus("RequestName", NAME) or False)
    return False


def on_chooser_call(conn, sender, path, iface, method, params, invocation):
    parent, title, options = params.unpack()
    with open(os.path.join(state["dir"], "next.json")) as f:
        plan = json.load(f)
    with open(os.path.join(state["dir"], "request.json"), "w") as f:
        json.dump({"method": method, "parent": parent, "title": title, "sender": sender,
                   "options": {k: plain(v) for k, v in options.items()}}, f)
    if plan["reply"] == "error":
        invocation.return_dbus_error("org.freedesktop.DBus.Error.UnknownMethod",
                                     "No such interface “org.freedesktop.portal.FileChooser”")
        return
    token = options.get("handle_token", "t")
    if plan["reply"] == "other-handle":
        token = "portal_chose_this"
    handle = PATH + "/request/" + sender[1:].replace(".", "_") + "/" + token
    state["registered"].append(bus.register_object(handle, request_info, on_request_call, None, None))
    invocation.return_value(GLib.Variant("(o)", (handle,)))
    delay_ms = int(plan.get("delay", 0) * 1000)
    if plan["reply"] == "quit":
        GLib.timeout_add(delay_ms, leave_and_come_back)
    else:
        GLib.timeout_add(delay_ms, respond, sender, handle, plan.get("code", 0), plan.get("uris", []))


def on_property(conn, sender, path, iface, name):
    return GLib.Variant("u", 3)


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: dbus-run-session -- fake_portal.py COMMAND [ARGS...]")
    bus.register_object(PATH, chooser_info, on_chooser_call, on_property, None)
    call_bus("RequestName", NAME)
    loop = GLib.MainLoop()
    child = subprocess.Popen(sys.argv[1:], env=dict(os.environ, FAKE_PORTAL_DIR=state["dir"]))
    status = {}

    def on_exit(pid, code):
        status["code"] = os.waitstatus_to_exitcode(code)
        loop.quit()

    GLib.child_watch_add(GLib.PRIORITY_DEFAULT, child.pid, on_exit)
    loop.run()
    sys.exit(status.get("code", 1) & 0xFF)


main()
