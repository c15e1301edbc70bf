// Opens walknet_view's page in headless Chromium and waits until it has drawn every robot
// named; writes, per robot, the tick drawn and where the page put its body and its L1 foot.
// Usage: node robots_check.js URL RESULT.json PREFIX...
const puppeteer = require("puppeteer-core");
const fs = require("fs");

const [url, resultFile, ...prefixes] = process.argv.slice(2);

async function main() {
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args: ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"],
  });
  try {
    const page = await browser.newPage();
    await page.setViewport({ width: 640, height: 400 });
    await page.goto(url, { waitUntil: "load" });
    await page.waitForFunction((ps) => window.walknetView && ps.every((p) => window.walknetView.drawnFrame(p) !== null),
                                { timeout: 30000 }, prefixes);
    const robots = await page.evaluate((ps) => {
      const v = window.walknetView;
      v.pause();
      return {
        listed: v.prefixes(),
        drawn: ps.map((p) => ({ prefix: p, tick: v.drawnFrame(p).tick, body: v.worldPosition(`${p}body`),
                                foot_L1: v.worldPosition(`${p}foot_L1`) })),
      };
    }, prefixes);
    fs.writeFileSync(resultFile, JSON.stringify(robots, null, 1));
  } finally {
    await browser.close();
  }
}
main().catch((e) => { console.error(e); process.exit(1); });
