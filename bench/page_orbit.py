#!/usr/bin/env python3
"""Times one orbit step of the page's 3D view: `holdfast serve` on a models folder, the page in
headless Chromium (selenium) runs a search on MODEL, then rotates the camera 30 times, drawing
each step and reading a pixel back (so the time is the drawing's, not the queueing's).

    bench/page_orbit.py [HOLDFAST] [MODELS_DIR] [MODEL]
    bench/page_orbit.py build/holdfast ../shared/meshes rocker-arm.obj

Headless Chromium draws WebGL in software (SwiftShader): the number says what such a browser
does, not what one with a GPU does.
"""
import os
import subprocess
import sys

from selenium import webdriver
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import WebDriverWait

holdfast = sys.argv[1] if len(sys.argv) > 1 else "build/holdfast"
models = sys.argv[2] if len(sys.argv) > 2 else "../shared/meshes"
model = sys.argv[3] if len(sys.argv) > 3 else "rocker-arm.obj"

server = subprocess.Popen([holdfast, "serve", "--port", "0", "--models", models], stdout=subprocess.PIPE, text=True)
url = server.stdout.readline().split()[1]
options = webdriver.ChromeOptions()
for argument in ["--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1280,800",
                 "--use-angle=swiftshader", "--enable-unsafe-swiftshader"]:
    options.add_argument(argument)
driver = webdriver.Chrome(options=options)
try:
    driver.get(f"{url}?model={model}&points=7&mu=0.2&solver=swap&run=1")
    WebDriverWait(driver, 600).until(lambda d: d.find_element(By.ID, "q1").text.strip()[:1].isdigit())
    milliseconds = driver.execute_script("""
      const view = state.drawing, gl = view.renderer.getContext(), axis = new THREE.Vector3(0, 1, 0);
      const pixel = new Uint8Array(4);
      view.render(); gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      const start = performance.now();
      for (let i = 0; i < 30; ++i) {
        view.camera.position.applyAxisAngle(axis, 0.05); view.camera.lookAt(view.controls.target);
        view.render(); gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      }
      return (performance.now() - start) / 30;""")
    triangles = driver.execute_script("return state.view.element_count")
    print(f"{model}: {triangles} triangles, {milliseconds:.1f} ms an orbit step, "
          f"load {os.getloadavg()[0]:.1f}")
finally:
    driver.quit()
    server.terminate()
    server.wait()
