<world><group>
    <translate x="1" />
    <transform><rotate angle="90" axisZ="1" /><translate x="1" /></transform>
    <models><model file="a.3d" /></models>
</group></world>