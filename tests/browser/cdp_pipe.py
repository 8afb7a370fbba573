"""Headless Chromium driven over the DevTools protocol on a pipe (--remote-debugging-pipe).

The command-line switches --dump-dom and --screenshot run script themselves, so they give
nothing with the page's scripts off; the protocol's DOM domain reads the document without the
page's scripts (Emulation.setScriptExecutionDisabled), and Page.printToPDF prints on a paper
the test chooses (A4) where --print-to-pdf prints on letter. Standard library only: the
protocol's messages are JSON, each ended by a NUL, Chromium reading them on its descriptor 3
and answering on 4.
"""

import base64
import json
import os
import shutil
import subprocess
import tempfile
import threading


class Browser:
    def __init__(self, program, flags, work, timeout):
        self.profile = tempfile.mkdtemp(prefix="profile-", dir=work)
        commands_read, self._commands = os.pipe()
        self._answers, answers_write = os.pipe()

        def descriptors():
            # Duplicated first: a pipe's own descriptor may already be 3 or 4.
            read, write = os.dup(commands_read), os.dup(answers_write)
            os.dup2(read, 3)
            os.dup2(write, 4)

        self.process = subprocess.Popen(
            [program, *flags, "--user-data-dir=" + self.profile, "--remote-debugging-pipe",
             "about:blank"], preexec_fn=descriptors, close_fds=False,
            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        os.close(commands_read)
        os.close(answers_write)
        self.log = []
        threading.Thread(target=self._read_log, daemon=True).start()
        # A page that never loads must not hang the test: Chromium is killed, the pipe closes.
        self._timer = threading.Timer(timeout, self.process.kill)
        self._timer.start()
        self._buffer = b""
        self._next = 0
        self._events = []
        self.session = None

    def _read_log(self):
        for line in self.process.stderr:
            self.log.append(line.decode("utf-8", "replace"))

    def _message(self):
        while b"\0" not in self._buffer:
            chunk = os.read(self._answers, 1 << 20)
            if not chunk:
                raise RuntimeError("Chromium closed the DevTools pipe (timed out or crashed)")
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, params=None, session=True):
        self._next += 1
        message = {"id": self._next, "method": method, "params": params or {}}
        if session and self.session:
            message["sessionId"] = self.session
        os.write(self._commands, json.dumps(message).encode() + b"\0")
        while True:
            answer = self._message()
            if answer.get("id") == self._next:
                if "error" in answer:
                    raise RuntimeError(method + ": " + json.dumps(answer["error"]))
                return answer["result"]
            self._events.append(answer)

    def wait_for(self, event):
        for i, e in enumerate(self._events):
            if e.get("method") == event:
                return self._events.pop(i)
        while True:
            message = self._message()
            if message.get("method") == event:
                return message
            self._events.append(message)

    def open(self, page, scripts=True):
        """A tab showing `page`, loaded (its load event fired), scripts on or off."""
        target = self.call("Target.createTarget", {"url": "about:blank"}, session=False)
        self.session = self.call("Target.attachToTarget",
                                 {"targetId": target["targetId"], "flatten": True},
                                 session=False)["sessionId"]
        if not scripts:
            self.call("Emulation.setScriptExecutionDisabled", {"value": True})
        self.call("Page.enable")
        self.call("Page.navigate", {"url": "file://" + os.path.abspath(page)})
        self.wait_for("Page.loadEventFired")

    def dom(self):
        root = self.call("DOM.getDocument", {"depth": 0})["root"]["nodeId"]
        return self.call("DOM.getOuterHTML", {"nodeId": root})["outerHTML"]

    def pdf(self, width_in, height_in):
        answer = self.call("Page.printToPDF", {"paperWidth": width_in, "paperHeight": height_in,
                                               "displayHeaderFooter": False,
                                               "printBackground": False})
        return base64.b64decode(answer["data"])

    def close(self):
        try:
            self.call("Browser.close", session=False)
        except (RuntimeError, OSError):
            pass
        try:
            self.process.wait(timeout=30)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        self._timer.cancel()
        for fd in (self._commands, self._answers):
            try:
                os.close(fd)
            except OSError:
                pass
        shutil.rmtree(self.profile, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exception):
        self.close()
