"""Helpers of the visual interface's tests (tests/viewer): constants, short scenario files,
runs written as result directories, the browser's console log, documentation screenshots."""

import os
import socket
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[2]
BOAT = REPO / "boats" / "ultime32.yaml"
ARTEFACTS = REPO / "tmp" / "artefacts"
DOCS_FIGURES = REPO / "docs" / "figures"
CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                 "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync"]


def scenario_file(directory, name, duration, perturbations=None, waves=None, locked=("yaw",)):
    """A copy of scenarios/heave_dirac.yaml with another duration, perturbations, sea."""
    data = yaml.safe_load((REPO / "scenarios" / "heave_dirac.yaml").read_text())
    data["name"] = name
    data["simulation"]["duration"] = duration
    data["dofs"] = {"locked": list(locked)}
    if perturbations is not None:
        data["perturbations"] = perturbations
    if waves is not None:
        data["waves"] = waves
    path = Path(directory) / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def simulate_to(directory, scenario):
    """Run BOAT in ``scenario`` as dvpp simulate does; the result directory."""
    from dvpp.run import run_simulation, write_outputs

    out = Path(directory) / "result"
    _, result = run_simulation(BOAT, scenario)
    write_outputs(result, out)
    return out


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def docs_figure(page, name):
    """Save a documentation screenshot when DVPP_DOCS_FIGURES=1 (docs/viewer.md)."""
    if os.environ.get("DVPP_DOCS_FIGURES") == "1":
        import io

        from PIL import Image

        DOCS_FIGURES.mkdir(parents=True, exist_ok=True)
        img = Image.open(io.BytesIO(page.screenshot()))
        img = img.resize((1000, round(img.height * 1000 / img.width)), Image.LANCZOS)
        img.convert("P", palette=Image.ADAPTIVE, colors=128).save(DOCS_FIGURES / name,
                                                                 optimize=True)


class PageLog:
    """Console errors and page errors of a playwright page."""

    IGNORED = ("GL Driver Message", "GPU stall", "WebGL-", "willReadFrequently")

    def __init__(self, page):
        self.errors = []
        page.on("console", self._console)
        page.on("pageerror", lambda exc: self.errors.append(f"pageerror: {exc}"))

    def _console(self, msg):
        if msg.type == "error" and not any(s in msg.text for s in self.IGNORED):
            self.errors.append(f"console.error: {msg.text}")
