import { PNG } from 'pngjs';
import { readFileSync, writeFileSync } from 'node:fs';
const [src, dst, x, y, w, h, s='2'] = process.argv.slice(2);
const img = PNG.sync.read(readFileSync(src));
const S = +s, X=+x, Y=+y, W=+w, H=+h;
const out = new PNG({width: W*S, height: H*S});
for (let j=0;j<H*S;j++) for (let i=0;i<W*S;i++) {
  const sx = X + Math.floor(i/S), sy = Y + Math.floor(j/S);
  const si = (sy*img.width+sx)*4, di=(j*W*S+i)*4;
  for (let k=0;k<4;k++) out.data[di+k] = img.data[si+k];
}
writeFileSync(dst, PNG.sync.write(out));
