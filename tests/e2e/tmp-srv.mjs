import { launch, open, shot, base } from './tmp-lib.mjs';
import { createServer } from 'node:http';
const b = await launch();
const pages = {};
const ctx = { b, open, shot, base, pages };
createServer(async (req, res) => {
  let body = '';
  for await (const c of req) body += c;
  try {
    const fn = new Function('ctx', `return (async () => { const {b, open, shot, base, pages} = ctx; ${body} })()`);
    const out = await fn(ctx);
    res.end(JSON.stringify(out, null, 1) + '\n');
  } catch (e) { res.end('ERR ' + (e.stack || e) + '\n'); }
}).listen(9333, () => console.log('listening'));
