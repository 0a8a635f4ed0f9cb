<world><group>
    <transform><rotate angle="10" y="1" /><translate x="1" /></transform>
    <transform><rotate time="4" y="1" /></transform>
    <models><model file="a.3d" /></models>
</group></world>