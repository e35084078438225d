// Playback of the recorded control steps: play/pause, speed, scrub bar and the clock. Time is a
// fractional frame index; 1x speed is real time (control_hz frames per second). Scrubbing pauses.
export function createPlayer(recording, onChange) {
  const last = recording.frames.length - 1;
  const hz = recording.control_hz;
  const playButton = document.getElementById('play');
  const scrub = document.getElementById('scrub');
  const speed = document.getElementById('speed');
  const clock = document.getElementById('clock');
  scrub.max = String(last);

  let t = 0;
  let playing = last > 0;

  function render() {
    const step = recording.frames[Math.round(t)].step;
    clock.textContent = `step ${step} / ${recording.frames[last].step} · ${(step / hz).toFixed(2)} s`;
    if (document.activeElement !== scrub || !playing) scrub.value = String(Math.round(t));
    playButton.textContent = playing ? 'Pause' : 'Play';
    onChange(t);
  }

  function setPlaying(on) {
    playing = on && last > 0;
    if (playing && t >= last) t = 0;  // play from the end restarts
    render();
  }

  function seek(frame) {
    t = Math.max(0, Math.min(last, frame));
    render();
  }

  playButton.addEventListener('click', () => setPlaying(!playing));
  scrub.addEventListener('input', () => {
    playing = false;
    seek(Number(scrub.value));
  });
  document.addEventListener('keydown', (e) => {
    if (e.code !== 'Space' || e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement) return;
    e.preventDefault();
    setPlaying(!playing);
  });

  // Advances the clock by `seconds` of wall time; at the end the replay loops.
  function tick(seconds) {
    if (!playing) return;
    t += seconds * hz * Number(speed.value);
    if (t > last) t = 0;
    render();
  }

  render();
  return { tick, seek, setPlaying, time: () => t, playing: () => playing, last };
}
