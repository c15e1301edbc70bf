// Drives walknet_view's page in a real headless Chromium (Debian's, by puppeteer-core) and
// writes what the page drew as JSON, for tests/viewer/viewer_page_test.cpp to compare
// with the forward kinematics of the logged angles.
// Usage: node page_check.js URL PREFIX RESULT.json SCREENSHOT.png
const puppeteer = require("puppeteer-core");
const fs = require("fs");

const [url, prefix, resultFile, screenshotFile] = process.argv.slice(2);
const LEGS = ["L1", "L2", "L3", "R1", "R2", "R3"];

async function main() {
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    // As root Chromium needs --no-sandbox; WebGL without a GPU through SwiftShader.
    args: ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--window-size=1280,800"],
  });
  try {
    const page = await browser.newPage();
    // The frame rate at 640 x 400: without a GPU, SwiftShader's cost grows steeply with the
    // pixels (docs/viewer.md has the numbers); the screenshot is taken at 1280 x 800.
    await page.setViewport({ width: 640, height: 400 });
    const errors = [];
    page.on("pageerror", (e) => errors.push(String(e)));
    await page.goto(url, { waitUntil: "load" });
    await page.waitForFunction((p) => window.walknetView && window.walknetView.drawnFrame(p) !== null, { timeout: 20000 }, prefix);
    // Frames per second over 3 s of the replayed run, after 2 s to settle (shaders compiled,
    // the first frames in): the page's own count of rendered frames. The best of up to
    // three windows: another process on the machine can only lower the rate, not raise it.
    await new Promise((r) => setTimeout(r, 2000));
    let fps = 0, framesReceivedPerS = 0;
    for (let attempt = 0; attempt < 3 && fps < 30; ++attempt) {
      const before = await page.evaluate(() => [window.walknetView.rendered(), window.walknetView.framesReceived(), performance.now()]);
      await new Promise((r) => setTimeout(r, 3000));
      const after = await page.evaluate(() => [window.walknetView.rendered(), window.walknetView.framesReceived(), performance.now()]);
      const seconds = (after[2] - before[2]) / 1000;
      if ((after[0] - before[0]) / seconds > fps) {
        fps = (after[0] - before[0]) / seconds;
        framesReceivedPerS = (after[1] - before[1]) / seconds;
      }
    }
    // Paused on a frame with a leg in swing and every leg drawn, a second or more into the
    // run: the log loops, and a trail begun again at its start has one point.
    let drawn = null;
    for (let attempt = 0; attempt < 200 && !drawn; ++attempt) {
      await page.evaluate(() => window.walknetView.pause());
      drawn = await page.evaluate((p, legs) => {
        const v = window.walknetView;
        const f = v.drawnFrame(p);
        if (f.tick < 100 || !f.legs.some((l) => l.state === "swing") ||
            !f.legs.every((l) => l.sensor_tick !== null && l.command_tick !== null)) return null;
        return {
          tick: f.tick,
          legs: f.legs.map((l, i) => ({
            leg: legs[i], sensor_tick: l.sensor_tick, command_tick: l.command_tick, state: l.state,
            foot: v.worldPosition(`${p}foot_${legs[i]}`), colour: v.colourOf(`${p}foot_${legs[i]}`),
          })),
        };
      }, prefix, LEGS);
      if (!drawn) {
        await page.evaluate(() => window.walknetView.resume());
        await new Promise((r) => setTimeout(r, 50));
      }
    }
    // Paused, the picture stays while frames go on arriving; the camera follows the body.
    const paused = await page.evaluate(async (p) => {
      const v = window.walknetView;
      const tick = v.drawnFrame(p).tick, received = v.framesReceived();
      await new Promise((r) => setTimeout(r, 700));
      return { tick_before: tick, tick_after: v.drawnFrame(p).tick, frames_meanwhile: v.framesReceived() - received,
               camera_target: v.cameraTarget(), body: v.drawnFrame(p).body.position,
               support_points: v.pointsDrawn(`${p}support`), support_in_frame: v.drawnFrame(p).support.length,
               trail_points: v.pointsDrawn(`${p}trail`), gait_ink: v.gaitInk() };
    }, prefix);
    await page.setViewport({ width: 1280, height: 800 });
    await new Promise((r) => setTimeout(r, 500));
    await page.screenshot({ path: screenshotFile });
    const colours = await page.evaluate(() => window.walknetView.colours);
    const terrainBoxes = await page.evaluate(() => window.walknetView.terrainBoxes());
    const result = {
      fps, frames_received_per_s: framesReceivedPerS,
      drawn, paused, colours, terrain_boxes: terrainBoxes, errors,
    };
    fs.writeFileSync(resultFile, JSON.stringify(result, null, 1));
    console.log(JSON.stringify({ fps: result.fps, frames_received_per_s: result.frames_received_per_s }));
  } finally {
    await browser.close();
  }
}
main().catch((e) => { console.error(e); process.exit(1); });
