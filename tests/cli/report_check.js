// node tests/cli/report_check.js NODE_MODULES REPORT_DIR [--fps]: opens the report in headless
// Debian chromium from file:// URLs as a reader would, and prints one JSON line of what it
// found: per page the images that failed to load, each video's duration and size, console
// errors, requests that were not file://; on each creature page the viewer's canvas (distinct
// colours, and whether two times on the slider differ), what its play button does (frames
// before, while and after playing) and, with --fps, its frame rate while playing (two
// seconds a page).
const path = require("path");
const fs = require("fs");
const { chromium } = require(path.resolve(process.argv[2], "playwright-core"));
const dir = path.resolve(process.argv[3]);
const measureFps = process.argv.includes("--fps");

(async () => {
  const browser = await chromium.launch({
    executablePath: "/usr/bin/chromium",
    args: ["--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader", "--use-angle=swiftshader",
           "--disable-background-networking", "--disable-component-update", "--disable-sync",
           "--no-first-run"],
  });
  const page = await browser.newPage({ viewport: { width: 1100, height: 900 } });
  const out = { pages: {}, console_errors: [], network: [] };
  page.on("console", (m) => { if (m.type() === "error") out.console_errors.push(m.text()); });
  page.on("pageerror", (e) => out.console_errors.push(String(e)));
  page.on("request", (r) => { if (!r.url().startsWith("file://")) out.network.push(r.url()); });
  const pages = fs.readdirSync(dir).filter((f) => f.endsWith(".html")).sort();
  for (const name of pages) {
    await page.goto("file://" + path.join(dir, name));
    await page.waitForLoadState("load");
    const r = await page.evaluate(async () => {
      const images = [...document.images].map((i) => ({ src: i.getAttribute("src"), ok: i.complete && i.naturalWidth > 0 }));
      const videos = await Promise.all([...document.querySelectorAll("video")].map((v) => new Promise((done) => {
        const report = () => done({ src: v.getAttribute("src"), duration: v.duration, width: v.videoWidth, height: v.videoHeight });
        if (v.readyState >= 1) report();
        else { v.addEventListener("loadedmetadata", report); v.addEventListener("error", () => done({ src: v.getAttribute("src"), error: true })); }
      })));
      return { images, videos, viewers: (window.flyerViewers || []).length };
    });
    if (r.viewers > 0) {
      // Colours of the canvas after the viewer showed frame k (slider moved as a user would).
      const at = async (k) => page.evaluate(async (k) => {
        const v = window.flyerViewers[0];
        v.pause();
        const slider = v.element.querySelector("input.time");
        slider.value = String(k);
        slider.dispatchEvent(new Event("input"));
        await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
        const c = document.createElement("canvas");
        c.width = v.canvas.width; c.height = v.canvas.height;
        const g = c.getContext("2d");
        g.drawImage(v.canvas, 0, 0);
        const d = g.getImageData(0, 0, c.width, c.height).data;
        const colours = new Set();
        let hash = 0;
        for (let i = 0; i < d.length; i += 4) {
          colours.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
          hash = (hash * 31 + d[i] + 7 * d[i + 1] + 13 * d[i + 2]) >>> 0;
        }
        return { frame: v.frame(), colours: colours.size, hash };
      }, k);
      const frames = await page.evaluate(() => window.flyerViewers[0].frames);
      const a = await at(0), b = await at(Math.floor(frames / 2));
      // The play button as a user presses it: from the paused middle frame it plays on (the
      // frame moves and the button offers Pause), and pressed again it stops there.
      const play = await page.evaluate(async () => {
        const v = window.flyerViewers[0];
        const button = v.element.querySelector("button.play");
        const wait = (ms) => new Promise((r) => setTimeout(r, ms));
        const paused = { frame: v.frame(), label: button.textContent };
        button.click();
        await wait(700);
        const playing = { frame: v.frame(), label: button.textContent };
        button.click();
        const stopped = { frame: v.frame(), label: button.textContent };
        await wait(400);
        return { paused, playing, stopped, later: v.frame() };
      });
      // Frame rate while playing: frames drawn in two seconds.
      const fps = !measureFps ? null : await page.evaluate(async () => {
        const v = window.flyerViewers[0];
        v.element.querySelector("button.play").click();
        const n0 = v.rendered, t0 = performance.now();
        await new Promise((r) => setTimeout(r, 2000));
        return (v.rendered - n0) / ((performance.now() - t0) / 1000);
      });
      r.viewer = { first: a, middle: b, differs: a.hash !== b.hash, play, fps };
    }
    out.pages[name] = r;
  }
  await browser.close();
  console.log(JSON.stringify(out));
})().catch((e) => { console.error("report_check: " + e); process.exit(1); });
