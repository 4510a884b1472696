import { launch, open, shot } from './tmp-lib.mjs';
const b = await launch();
for (const [w,h] of [[1280,800],[1920,1080]]) {
  for (const id of ['ray.cast','ray.trace']) {
    const p = await open(b, '#'+id, w, h);
    await shot(p, `${id}-${w}`);
    console.log(id, w, p.url(), await p.evaluate(()=>[window.stepwise.step_index(), window.stepwise.total_steps()]), p.errors);
    await p.context().close();
  }
}
await b.close();
