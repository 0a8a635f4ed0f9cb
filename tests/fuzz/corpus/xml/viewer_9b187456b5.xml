<world>
<window width="320" height="240" />
<camera><position x="6" y="4" z="8" /><lookAt x="0" y="0" z="0" /></camera>
<lights><light type="point" posX="5" posY="10" posZ="5" /></lights>
<group>
<models>
<model file="sphere_1_8_8.3d"><texture file="tex.png" /></model>
</models>
<group>
<transform><rotate time="10" x="0" y="1" z="0" /><translate x="3" y="0" z="0" /></transform>
<models>
<model file="sphere_1_8_8.3d" />
</models>
</group>
</group>
</world>
