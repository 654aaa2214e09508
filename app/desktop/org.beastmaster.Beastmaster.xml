<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-beastmaster-creature">
    <comment>beastmaster creature document</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.beast.json" weight="60"/>
    <icon name="org.beastmaster.Beastmaster"/>
  </mime-type>
</mime-info>
