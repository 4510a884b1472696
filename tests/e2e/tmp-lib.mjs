import { chromium } from 'playwright-core';
export const base = 'http://localhost:8091/';
export async function launch() {
  return chromium.launch({executablePath:'/usr/bin/chromium', args:['--no-sandbox','--disable-gpu']});
}
export async function open(browser, hash, w=1280, h=800) {
  const ctx = await browser.newContext({viewport:{width:w,height:h}});
  const page = await ctx.newPage();
  page.errors = [];
  page.on('console', m => { if (m.type()==='error' || m.type()==='warning') page.errors.push(m.type()+': '+m.text()); });
  page.on('pageerror', e => page.errors.push('pageerror: '+String(e)));
  await page.goto(base + '?nosw' + hash);
  await page.waitForFunction(() => window.stepwise && window.stepwise.frame_count() > 0, null, {timeout:30000});
  await page.waitForTimeout(1000);
  return page;
}
export async function shot(page, name) { await page.waitForTimeout(300); await page.screenshot({path:`/tmp/ux2/${name}.png`}); }
