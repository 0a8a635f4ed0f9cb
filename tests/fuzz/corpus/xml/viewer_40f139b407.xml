<world>
<window width="320" height="240" />
<camera><position x="4" y="3" z="5" /><lookAt x="0" y="0" z="0" /></camera>
<lights><light type="point" posX="5" posY="8" posZ="4" /></lights>
<group>
<models>
<model file="sphere_1_16_12.3d"><texture file="tex.png" /></model>
</models>
<group>
<transform><rotate time="4" x="0" y="1" z="0" /><translate x="2" y="0" z="0" /></transform>
<models><model file="box_1_1.3d"><color><diffuse R="200" G="60" B="40" /></color></model></models>
</group>
</group>
</world>
