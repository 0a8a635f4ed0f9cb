<?xml version="1.0"?>
<!-- a comment with <group> in it -->
<world>
  <camera><position x="1" y="2" z="3"/><lookAt x="0" y="0" z="0"/></camera>
  <group><transform><translate x="1" y="0" z="0"/><rotate time="4" x="0" y="1" z="0"/>
    </transform><models><model file="sphere_1_8_8.3d"><color><diffuse R="10" G="20" B="30"/>
    </color></model></models><group><models><model file="box_1_1.3d" r="0.5"/></models></group>
  </group>
  <!-- </world> -->
  <Group><transform><scale x="2" y="" z="2"/><translate X="1"/></transform></Group>
  <models><model file="cone_1_2_8_2.3d" shape="x"/></models>
  <lihgts/>
  <group><transform><rotate angle="a" x="1"/></transform><![CDATA[ <group> ]]></group>
  <models><model file="box_1_1.3d"/></models>
  <group/>
</world>
