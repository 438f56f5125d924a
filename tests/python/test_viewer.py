"""The page of a plan (--scene OUT.html) in a real browser: headless Chromium (Debian's chromium, SwiftShader WebGL)
opens it from disk, the page says it is ready, lists each grasp with the JSON's epsilon, fetches nothing, and its
screenshot shows the object and the hands in their own colours. Skipped where Chromium is not installed."""
import json
import os
import re
import shutil
import subprocess

import numpy as np
import pytest

CLI = os.environ["GRASPKIT_CLI"]
DATA = os.environ["GRASPKIT_TEST_DATA"]
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
pytestmark = pytest.mark.skipif(CHROMIUM is None, reason="Chromium (Debian: chromium) is not installed")
FLAGS = ["--headless=new", "--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader",
         "--window-size=1200,900", "--virtual-time-budget=30000", "--disable-background-networking",
         "--host-resolver-rules=MAP * ~NOTFOUND"]  # no name resolves: a page that fetched would fail to


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    folder = tmp_path_factory.mktemp("viewer")
    html = folder / "plan.html"
    run = subprocess.run([CLI, "plan", os.path.join(DATA, "ycb_021_bleach_cleanser.obj"), "--hand", "barrett", "--env",
                          os.path.join(DATA, "table.off"), "--count", "10", "--scene", str(html), "--json"],
                         check=True, capture_output=True, text=True)
    return html, json.loads(run.stdout)


def test_the_page_is_one_file_that_fetches_nothing(page):
    html, _ = page
    text = html.read_text()
    assert not re.search(r"""(?:src|href)\s*=\s*["']?(?:https?:)?//""", text)
    assert not re.search(r"""\b(?:import|fetch)\s*\(\s*["'](?:https?:)?//""", text)
    assert os.path.getsize(html) < 20e6


def test_chromium_lists_every_grasp_with_its_epsilon(page):
    html, plan = page
    dom = subprocess.run([CHROMIUM, *FLAGS, "--dump-dom", html.as_uri()], capture_output=True, text=True, timeout=180).stdout
    assert 'data-graspkit-ready="true"' in dom
    listed = [float(e) for e in re.findall(r'class="graspkit-grasp[^"]*"[^>]*data-epsilon="([^"]+)"', dom)]
    assert listed == [g["quality"] for g in plan["grasps"]]
    assert len(listed) == 10


def test_the_screenshot_shows_the_object_and_the_hands(page):
    html, _ = page
    shot = html.with_suffix(".png")
    subprocess.run([CHROMIUM, *FLAGS, "--screenshot=%s" % shot, html.as_uri()], capture_output=True, timeout=180)
    Image = pytest.importorskip("PIL.Image")
    hsv = np.asarray(Image.open(shot).convert("RGB").convert("HSV"))[:, :900].astype(float)  # the canvas
    saved = os.environ.get("GRASPKIT_SCREENSHOT")
    if saved:
        shutil.copyfile(shot, saved)
    hue, saturated = hsv[:, :, 0] * 360 / 255, (hsv[:, :, 1] > 60) & (hsv[:, :, 2] > 60)
    # The object's tan and the hands' colours (none of them tan), each on at least 2% of the canvas.
    tan = saturated & (hue > 25) & (hue < 50)
    hands = saturated & ((hue < 15) | (hue > 60))
    assert tan.mean() > 0.02, tan.mean()
    assert hands.mean() > 0.02, hands.mean()
