<world>
    <Camera><Position x="1" y="2" z="3" /><LOOKAT x="0" y="0" z="0" /></Camera>
    <group><transform><translate time="4"><Point x="1" /><Point y="1" /><point x="-1" /><point y="-1" /></translate></transform>
    <Models><MODEL file="a.3d" /></Models></group>
</world>