<?xml version="1.0" encoding="UTF-8"?>
<!-- A .pairlab study is an SQLite database: the name tells it from any other one. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-pairlab-study">
    <comment>PairLab study</comment>
    <sub-class-of type="application/vnd.sqlite3"/>
    <generic-icon name="pairlab-studio"/>
    <glob pattern="*.pairlab"/>
  </mime-type>
</mime-info>
