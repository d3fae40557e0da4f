# Example workflow for a hosted CI (GitHub Actions): the same command as .ci/run, on the Debian
# release bcisim is built and baselined on, with the regression reports published:
#   - build/regress/report.md (GCC) and build-sanitize/regress/report.md (clang, ASan + UBSan) on the job's
#     summary page;
#   - build/regress/junit.xml as test results (one test case per regression scenario, one
#     failure per regressed value);
#   - the runs, logs and reports as an artifact, to look at what moved.
# A change that moves a figure fails this job unless the same commit updates
# results/baselines/ (bcisim regress --update --reason TEXT; README.md, "Keeping figures under
# regression").
name: ci
on:
  push:
  pull_request:
jobs:
  test:
    runs-on: ubuntu-latest
    container: debian:bookworm   # the baselines are byte-exact for Debian 12's compilers and libraries
    timeout-minutes: 90
    steps:
      - uses: actions/checkout@v4
      - name: Tests and regression suite (scripts/test)
        run: bash scripts/test
      - name: Regression reports on the summary page
        if: always()
        run: |
          for report in build/regress/report.md build-sanitize/regress/report.md; do
            if [ -f "$report" ]; then
              echo "### $report" >> "$GITHUB_STEP_SUMMARY"
              cat "$report" >> "$GITHUB_STEP_SUMMARY"
            fi
          done
      - name: Regression results as tests
        if: always()
        uses: mikepenz/action-junit-report@v4
        with:
          report_paths: build/regress/junit.xml
          check_name: bcisim regress
      - name: Keep the regression runs
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: regress
          path: |
            build/regress
            build-sanitize/regress
          if-no-files-found: ignore
