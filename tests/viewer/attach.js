// A browser on walknet_view's page for as long as a walk lasts: opens URL as soon as the
// server answers (it may not be up yet), then writes the frames the page received to
// RESULT.json twice a second ("browser launched" on stdout once it can), until it is stopped or SECONDS
// (default 120) have passed.
// Usage: node attach.js URL RESULT.json [SECONDS]
const puppeteer = require("puppeteer-core");
const fs = require("fs");

const [url, resultFile, seconds = "120"] = process.argv.slice(2);
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function main() {
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args: ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"],
  });
  const page = await browser.newPage();
  await page.setViewport({ width: 640, height: 400 });
  console.log("browser launched");
  const deadline = Date.now() + 1000 * Number(seconds);
  for (;;) {
    // A refused connection fails at once; a page that loads slowly on a busy machine is waited for.
    try { await page.goto(url, { waitUntil: "load", timeout: 30000 }); break; }
    catch (e) { if (Date.now() > deadline) throw e; await sleep(100); }
  }
  while (Date.now() < deadline) {
    const frames = await page.evaluate(() => (window.walknetView ? window.walknetView.framesReceived() : 0));
    // Whole or not at all, for a reader at any moment.
    fs.writeFileSync(resultFile + ".part", JSON.stringify({ frames_received: frames }));
    fs.renameSync(resultFile + ".part", resultFile);
    await sleep(500);
  }
  await browser.close();
}
main().catch((e) => { console.error(e); process.exit(1); });
