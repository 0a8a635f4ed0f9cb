<!-- A static solar system, the course's phase-2 demo: the Sun, the eight planets in order
     with their major moons as child groups, and Saturn's ring drawn as a flattened sphere.
     Distances and sizes are compressed (not to scale) so that everything fits one view;
     each planet sits at its own angle around the Sun so none hides another.
     Models use course names, which orreryc tessellates without a generator step. -->
<world>
    <window width="1024" height="640" />
    <camera>
        <position x="6" y="26" z="44" />
        <lookAt x="2" y="-6" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="70" near="0.5" far="1000" />
    </camera>
    <group> <!-- the Sun -->
        <transform> <scale x="4" y="4" z="4" /> </transform>
        <models> <model file="sphere_1_24_16.3d" /> </models>
    </group>
    <group> <!-- Mercury -->
        <transform> <rotate angle="20" x="0" y="1" z="0" /> <translate x="7" y="0" z="0" />
                    <scale x="0.35" y="0.35" z="0.35" /> </transform>
        <models> <model file="sphere_1_12_8.3d" /> </models>
    </group>
    <group> <!-- Venus -->
        <transform> <rotate angle="75" x="0" y="1" z="0" /> <translate x="10" y="0" z="0" />
                    <scale x="0.8" y="0.8" z="0.8" /> </transform>
        <models> <model file="sphere_1_16_12.3d" /> </models>
    </group>
    <group> <!-- Earth and the Moon -->
        <transform> <rotate angle="130" x="0" y="1" z="0" /> <translate x="13.5" y="0" z="0" />
                    <rotate angle="23.4" x="0" y="0" z="1" /> </transform>
        <models> <model file="sphere_1_16_12.3d" /> </models>
        <group>
            <transform> <translate x="2" y="0" z="0" /> <scale x="0.27" y="0.27" z="0.27" /> </transform>
            <models> <model file="sphere_1_12_8.3d" /> </models>
        </group>
    </group>
    <group> <!-- Mars, Phobos and Deimos -->
        <transform> <rotate angle="190" x="0" y="1" z="0" /> <translate x="17" y="0" z="0" />
                    <scale x="0.55" y="0.55" z="0.55" /> </transform>
        <models> <model file="sphere_1_16_12.3d" /> </models>
        <group>
            <transform> <translate x="1.8" y="0" z="0" /> <scale x="0.2" y="0.2" z="0.2" /> </transform>
            <models> <model file="sphere_1_12_8.3d" /> </models>
        </group>
        <group>
            <transform> <translate x="0" y="0" z="2.6" /> <scale x="0.15" y="0.15" z="0.15" /> </transform>
            <models> <model file="sphere_1_12_8.3d" /> </models>
        </group>
    </group>
    <group> <!-- Jupiter and the Galilean moons -->
        <transform> <rotate angle="240" x="0" y="1" z="0" /> <translate x="24" y="0" z="0" /> </transform>
        <group>
            <transform> <scale x="2.4" y="2.3" z="2.4" /> </transform>
            <models> <model file="sphere_1_24_16.3d" /> </models>
        </group>
        <group>
            <transform> <rotate angle="0" x="0" y="1" z="0" /> <translate x="3.2" y="0" z="0" />
                        <scale x="0.25" y="0.25" z="0.25" /> </transform>
            <models> <model file="sphere_1_12_8.3d" /> </models>
        </group>
        <group>
            <transform> <rotate angle="90" x="0" y="1" z="0" /> <translate x="3.8" y="0" z="0" />
                        <scale x="0.22" y="0.22" z="0.22" /> </transform>
            <models> <model file="sphere_1_12_8.3d" /> </models>
        </group>
        <group>
            <transform> <rotate angle="180" x="0" y="1" z="0" /> <translate x="4.6" y="0" z="0" />
                        <scale x="0.35" y="0.35" z="0.35" /> </transform>
            <models> <model file="sphere_1_12_8.3d" /> </models>
        </group>
        <group>
            <transform> <rotate angle="270" x="0" y="1" z="0" /> <translate x="5.5" y="0" z="0" />
                        <scale x="0.32" y="0.32" z="0.32" /> </transform>
            <models> <model file="sphere_1_12_8.3d" /> </models>
        </group>
    </group>
    <group> <!-- Saturn, its ring and Titan -->
        <transform> <rotate angle="300" x="0" y="1" z="0" /> <translate x="32" y="0" z="0" />
                    <rotate angle="26.7" x="0" y="0" z="1" /> </transform>
        <group>
            <transform> <scale x="2" y="1.8" z="2" /> </transform>
            <models> <model file="sphere_1_24_16.3d" /> </models>
        </group>
        <group> <!-- the ring: a sphere squashed flat -->
            <transform> <scale x="3.6" y="0.02" z="3.6" /> </transform>
            <models> <model file="sphere_1_48_4.3d" /> </models>
        </group>
        <group>
            <transform> <translate x="0" y="0" z="4.8" /> <scale x="0.3" y="0.3" z="0.3" /> </transform>
            <models> <model file="sphere_1_12_8.3d" /> </models>
        </group>
    </group>
    <group> <!-- Uranus, tipped on its side -->
        <transform> <rotate angle="345" x="0" y="1" z="0" /> <translate x="39" y="0" z="0" />
                    <rotate angle="97.8" x="0" y="0" z="1" /> <scale x="1.3" y="1.3" z="1.3" /> </transform>
        <models> <model file="sphere_1_16_12.3d" /> </models>
    </group>
    <group> <!-- Neptune and Triton -->
        <transform> <rotate angle="45" x="0" y="1" z="0" /> <translate x="45" y="0" z="0" />
                    <scale x="1.25" y="1.25" z="1.25" /> </transform>
        <models> <model file="sphere_1_16_12.3d" /> </models>
        <group>
            <transform> <translate x="-2.2" y="0.5" z="0" /> <scale x="0.2" y="0.2" z="0.2" /> </transform>
            <models> <model file="sphere_1_12_8.3d" /> </models>
        </group>
    </group>
</world>
