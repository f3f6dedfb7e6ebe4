#!/usr/bin/env python3
"""The README's screenshot of `uam view` (docs/figures/viewer.png): the default 2D poses with
the letter S (examples/shapes/letter-s.svg, fitted to the first pose) riding sam, uam-rest and
uam-mid at t = 0.62, in headless Chromium (Debian's chromium, chromium-driver, python3-selenium).
Usage: scripts/viewer-screenshot.py [OUT.png]   (after scripts/build.sh)
"""
import os
import subprocess
import sys
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "docs", "figures", "viewer.png")
server = subprocess.Popen([os.path.join(ROOT, "build", "uam"), "view", "--port", "0"],
                          stdout=subprocess.PIPE, text=True)
url = server.stdout.readline().split("serving ")[1].split(" ")[0]
options = webdriver.ChromeOptions()
options.binary_location = "/usr/bin/chromium"
for flag in ["--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1400,860",
             "--hide-scrollbars"]:
    options.add_argument(flag)
driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
try:
    driver.get(url)
    driver.execute_async_script("const done = arguments[0]; window.uam.ready.then(() => done());")
    driver.find_element(By.ID, "shape-file").send_keys(
        os.path.join(ROOT, "examples", "shapes", "letter-s.svg"))
    time.sleep(1.0)
    driver.execute_script("window.uam.setT(0.62)")
    driver.execute_async_script("const done = arguments[0]; window.uam.idle().then(() => done());")
    time.sleep(0.5)
    driver.save_screenshot(out)
    print(out)
finally:
    driver.quit()
    server.terminate()
    server.wait()
