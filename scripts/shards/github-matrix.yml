# A campaign split into 4 shards as a CI matrix (GitHub Actions syntax; other CI systems have the
# same idea): each job runs one shard and uploads its database; a last job merges and gates.
name: fault-campaign
on: [workflow_dispatch]
jobs:
  shard:
    runs-on: ubuntu-latest
    strategy:
      matrix: {shard: [1, 2, 3, 4]}
    steps:
      - uses: actions/checkout@v4
      - run: bash scripts/setup.sh && cmake -S . -B build -G Ninja && cmake --build build --target hilbench
      - run: build/tools/hilbench campaign fault_injection/campaigns/sensor_dropouts.yaml --shard ${{ matrix.shard }}/4 --db shard-${{ matrix.shard }}.db --quiet
      - uses: actions/upload-artifact@v4
        with: {name: shard-${{ matrix.shard }}, path: shard-${{ matrix.shard }}.db}
  merge:
    needs: shard
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - uses: actions/download-artifact@v4
        with: {merge-multiple: true}
      - run: bash scripts/setup.sh && cmake -S . -B build -G Ninja && cmake --build build --target hilbench
      - run: build/tools/hilbench merge all.db shard-*.db && build/tools/hilbench report all.db --html report --junit junit.xml
      - run: build/tools/hilbench compare baseline.db all.db   # the regression gate (baseline from the last release)
