// What a browser test found: each check's result as one line on stdout, and the exit status
// (1 when any failed) at the end, so that one run reports every failure rather than the first.
export class Checks {
  failures = [];

  // Records `ok` for the check named `what`; `detail` says what was seen.
  expect(ok, what, detail = '') {
    const line = `${ok ? 'ok  ' : 'FAIL'} ${what}${detail ? `: ${detail}` : ''}`;
    console.log(line);
    if (!ok) this.failures.push(line);
    return ok;
  }

  // A page's watch list (browser_page.mjs openPage) must stay empty.
  expectNoProblems(problems, what) {
    return this.expect(problems.length === 0, `${what}: no request, console error or page error`,
      problems.join('\n    '));
  }

  // Runs `body`, recording an exception as a failure of `what` instead of ending the test.
  async attempt(what, body) {
    try {
      await body();
    } catch (e) {
      this.expect(false, what, e.stack || String(e));
    }
  }

  exit() {
    if (this.failures.length) console.log(`\n${this.failures.length} check(s) failed`);
    process.exit(this.failures.length ? 1 : 0);
  }
}
