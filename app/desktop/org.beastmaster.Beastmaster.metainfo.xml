<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.beastmaster.Beastmaster</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>beastmaster</name>
  <summary>Rough out creatures from the parts of real animals</summary>
  <description>
    <p>
      beastmaster is a creature editor for concept artists. Pick a part of a real animal for
      each of 17 slots (head, neck, chest, abdomen, tail and the limbs), place the parts with
      gizmos and connect them: the bones of the connecting part stretch, thicken and gain or
      lose vertebrae by rules of vertebrate anatomy, and the skin follows until the chimera
      reads as one animal.
    </p>
    <p>
      Out come a silhouette or a picture to draw over, an all-quad base mesh for sculpting
      (OBJ, glTF, STL) and the skeleton.
    </p>
  </description>
  <launchable type="desktop-id">org.beastmaster.Beastmaster.desktop</launchable>
  <provides>
    <binary>beastmaster</binary>
    <mediatype>application/x-beastmaster-creature</mediatype>
  </provides>
  <categories>
    <category>Graphics</category>
    <category>3DGraphics</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-17"/>
  </releases>
</component>
